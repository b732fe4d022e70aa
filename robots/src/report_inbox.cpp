#include "report_inbox.hpp"

#include <algorithm>
#include <cstdio>
#include <tuple>

#include "escort/wire/convert.hpp"

namespace escort::robots {

void ReportInbox::add(msg::Report&& m) {
  auto& r = inbox_[{m.robot_id(), m.tick()}];
  r.patch.cells = std::move(m.cell_index());
  r.patch.values = std::move(m.value());
  r.sightings = wire::sightingsOf(m);
}

std::vector<ScoutReport> ReportInbox::take(const std::vector<int>& ids, std::uint64_t tick, bool everything) {
  std::vector<ScoutReport> out;
  for (auto it = inbox_.begin(); it != inbox_.end();) {
    const auto [id, t] = it->first;
    const bool wanted = everything || (t == tick && std::find(ids.begin(), ids.end(), id) != ids.end());
    if (wanted) out.push_back({id, static_cast<long>(t), std::move(it->second.patch), std::move(it->second.sightings)});
    if (wanted || t <= tick)
      it = inbox_.erase(it);
    else
      ++it;
  }
  std::sort(out.begin(), out.end(),
            [](const auto& a, const auto& b) { return std::tie(a.tick, a.scout_id) < std::tie(b.tick, b.scout_id); });
  return out;
}

void ReportInbox::purge(std::uint64_t lo, std::uint64_t hi) {
  std::erase_if(inbox_, [&](const auto& e) { return e.first.second < lo || e.first.second > hi; });
}

void PatchCounter::count(const Guid& writer, int id, std::uint64_t seq) {
  auto [it, fresh] = writers_.try_emplace(writer, Writer{seq, seq, 0});
  auto& w = it->second;
  if ((fresh && seq > 0 && !from_first_) || (!fresh && seq > w.last + 1))
    std::fprintf(stderr, "escort-convoy: scout %d: reports %llu..%llu of its writer never came\n", id,
                 static_cast<unsigned long long>(fresh ? 0 : w.last + 1), static_cast<unsigned long long>(seq - 1));
  w.first = std::min(w.first, seq);
  w.last = std::max(w.last, seq);
  ++w.received;
}

std::uint64_t PatchCounter::sent() const {
  std::uint64_t n = 0;
  for (const auto& [guid, w] : writers_) n += w.last + 1 - (from_first_ ? w.first : 0);
  return n;
}

std::uint64_t PatchCounter::received() const {
  std::uint64_t n = 0;
  for (const auto& [guid, w] : writers_) n += w.received;
  return n;
}

}  // namespace escort::robots
