#include "spy_record_hook.hpp"

#include <iostream>
#include <memory>

#include "spy_record.hpp"
#include "spy_topics.hpp"

namespace escort::tools::spy {

namespace {

// The spy's way of joining (its --profile), on any domain.
rec::Join joinLike(const Globals& g) {
  return [g](int domain, eprosima::fastdds::dds::DomainParticipantListener* listener) {
    Globals on = g;
    on.domain = domain;
    return joinDomain(on, listener);
  };
}

}  // namespace

Run setupRecord(CLI::App& cmd) {
  auto o = std::make_shared<rec::RecordOptions>();
  rec::addRecordOptions(cmd, *o);
  return [o](const Globals& g) { return rec::runRecord(g.domain, joinLike(g), *o); };
}

Run setupPlay(CLI::App& cmd) {
  auto o = std::make_shared<rec::PlayOptions>();
  rec::addPlayOptions(cmd, *o);
  return [o](const Globals& g) { return rec::runPlay(g.domain, joinLike(g), *o); };
}

int echoFromFile(const EchoCommandOptions& o) {
  EchoPrinter printer(o.print);
  std::size_t printed = 0;
  rec::readRecording(o.from, resolveTopic(o.topic), [&](const rec::RecordedSample& s) {
    const SampleMeta meta{s.topic, s.source_ns, s.writer, s.seq};
    if (printer.print(s.json, meta, std::cout)) ++printed;
    return o.count == 0 || printed < o.count;
  });
  return (o.timeout > 0 && printed == 0) ? 1 : 0;
}

}  // namespace escort::tools::spy
