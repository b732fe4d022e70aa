#include "spy_echo.hpp"
#include "spy_record_hook.hpp"

#include <chrono>
#include <ctime>
#include <iostream>
#include <sstream>

#include "escort/core/error.hpp"
#include "spy_filter.hpp"
#include "spy_topics.hpp"
#include "topic_table.hpp"

namespace escort::tools::spy {

using Json = nlohmann::ordered_json;

std::string guidString(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::ostringstream s;
  s << guid;
  return s.str();
}

SampleMeta sampleMeta(const std::string& topic, const eprosima::fastdds::dds::SampleInfo& info) {
  SampleMeta m;
  m.topic = topic;
  m.source_timestamp_ns = static_cast<std::int64_t>(info.source_timestamp.seconds()) * 1'000'000'000 +
                          static_cast<std::int64_t>(info.source_timestamp.nanosec());
  m.writer_guid = guidString(info.sample_identity.writer_guid());
  m.sequence_number = info.sample_identity.sequence_number().to64long();
  m.reception_timestamp_ns = static_cast<std::int64_t>(info.reception_timestamp.seconds()) * 1'000'000'000 +
                             static_cast<std::int64_t>(info.reception_timestamp.nanosec());
  return m;
}

void addEchoPrintOptions(CLI::App& cmd, EchoPrintOptions& o) {
  cmd.add_flag("--json", o.json, "one JSON object per line instead of the human-readable form");
  cmd.add_option("--field", o.field, "print only this field, a dotted path: pose.x, poses.0.robot_id");
  cmd.add_option("--filter", o.filter,
                 "print only the samples for which EXPR holds: robot_id == 3 && behaviour == \"MC\" "
                 "(== != < <= > >=, && || !, parentheses, numbers, \"strings\", true false null)");
  cmd.add_flag("--info", o.info, "add the source timestamp, writer GUID and sequence number");
}

namespace {

// "2026-12-18T01:50:00.123456789Z"
std::string isoTime(std::int64_t ns) {
  const std::time_t secs = static_cast<std::time_t>(ns / 1'000'000'000);
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char buf[64];
  const auto n = std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  std::snprintf(buf + n, sizeof buf - n, ".%09lldZ", static_cast<long long>(ns % 1'000'000'000));
  return buf;
}

Json infoJson(const SampleMeta& m) {
  return {{"topic", m.topic},
          {"source_timestamp", isoTime(m.source_timestamp_ns)},
          {"writer_guid", m.writer_guid},
          {"sequence_number", m.sequence_number}};
}

bool isScalarArray(const Json& v) {
  for (const auto& e : v)
    if (e.is_structured()) return false;
  return true;
}

std::string scalar(const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// The human-readable form: YAML-like, as `ros2 topic echo` prints.
void printHuman(const Json& v, int indent, std::ostream& out) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  if (v.is_object()) {
    for (const auto& [k, e] : v.items()) {
      if (e.is_object() && !e.empty()) {
        out << pad << k << ":\n";
        printHuman(e, indent + 2, out);
      } else if (e.is_array() && !isScalarArray(e)) {
        out << pad << k << ":\n";
        printHuman(e, indent + 2, out);
      } else {
        out << pad << k << ": " << (e.is_array() ? e.dump() : scalar(e)) << "\n";
      }
    }
  } else if (v.is_array()) {
    for (const auto& e : v) {
      if (e.is_structured() && !e.empty()) {
        out << pad << "-\n";
        printHuman(e, indent + 2, out);
      } else {
        out << pad << "- " << scalar(e) << "\n";
      }
    }
  } else {
    out << pad << scalar(v) << "\n";
  }
}

}  // namespace

EchoPrinter::EchoPrinter(EchoPrintOptions o) : options_(std::move(o)) {
  if (options_.filter.empty()) return;
  try {
    filter_ = std::make_unique<Filter>(Filter::parse(options_.filter));
  } catch (const FilterError& e) {
    throw UsageError("--filter: " + std::string(e.what()) + " at position " + std::to_string(e.position()) + ":\n  " +
                     options_.filter + "\n  " + std::string(e.position(), ' ') + "^");
  }
}

EchoPrinter::~EchoPrinter() = default;
EchoPrinter::EchoPrinter(EchoPrinter&&) noexcept = default;
EchoPrinter& EchoPrinter::operator=(EchoPrinter&&) noexcept = default;

bool EchoPrinter::print(const Json& sample, const SampleMeta& meta, std::ostream& out) {
  if (filter_ && !filter_->matches(sample)) return false;
  Json body = sample;
  if (!options_.field.empty()) {
    body = lookupField(sample, options_.field);
    if (body.is_null()) return false;
  }
  if (options_.json) {
    if (options_.info) {
      Json j = body.is_object() ? body : Json{{options_.field, body}};
      j["_info"] = infoJson(meta);
      out << j.dump() << std::endl;
    } else {
      out << body.dump() << std::endl;
    }
    return true;
  }
  if (options_.info) {
    const Json i = infoJson(meta);
    out << "# " << meta.topic << "  source " << i["source_timestamp"].get<std::string>() << "  writer "
        << meta.writer_guid << "  seq " << meta.sequence_number << "\n";
  }
  if (!options_.field.empty() && !body.is_structured())
    out << scalar(body) << "\n";
  else
    printHuman(body, 0, out);
  if (options_.field.empty() || body.is_structured()) out << "---\n";
  out << std::flush;
  return true;
}

}  // namespace escort::tools::spy

// ---- the live `echo` command ----

namespace escort::tools::spy {

namespace {

int runEcho(const EchoCommandOptions& o, const Globals& g) {
  const std::string topic = resolveTopic(o.topic);
  EchoPrinter printer(o.print);  // a bad --filter: exit 2 before joining the domain
  if (!o.from.empty()) return echoFromFile(o);
  auto p = joinDomain(g);
  auto tap = makeTap(*p, topic, 400);  // the clock comes faster than a terminal prints
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.timeout);
  std::size_t printed = 0;
  auto done = [&] { return o.count > 0 && printed >= o.count; };
  while (!escort::wire::stopRequested() && !done() && (o.timeout <= 0 || std::chrono::steady_clock::now() < deadline)) {
    if (!tap->reader()->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 200'000'000))) continue;
    tap->drain([&](const Json& j, const SampleMeta& m, std::size_t) {
      if (!done() && printer.print(j, m, std::cout)) ++printed;
    });
  }
  return (o.timeout > 0 && printed == 0) ? 1 : 0;
}

}  // namespace

Run setupEcho(CLI::App& cmd) {
  auto o = std::make_shared<EchoCommandOptions>();
  cmd.add_option("topic", o->topic, "topic to read: " + topicShortNames())
      ->required();
  cmd.add_option("-n,--count", o->count, "stop after this many printed samples (0: never)")->capture_default_str();
  cmd.add_option("--timeout", o->timeout, "give up after this many seconds; exit 1 if nothing came (0: never)");
  cmd.add_option("--from", o->from, "read the samples from a recording (escort-spy record) instead of the domain");
  addEchoPrintOptions(cmd, o->print);
  return [o](const Globals& g) { return runEcho(*o, g); };
}

}  // namespace escort::tools::spy
