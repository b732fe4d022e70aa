#include "spy_command.hpp"

#include "escort/wire/participant_extras.hpp"

namespace escort::tools::spy {

std::unique_ptr<escort::wire::Participant> joinDomain(const Globals& g,
                                                      eprosima::fastdds::dds::DomainParticipantListener* listener) {
  if (!g.profile.empty()) escort::wire::useParticipantProfileFile(g.profile);
  return std::make_unique<escort::wire::Participant>(g.domain, "escort-spy", listener);
}

}  // namespace escort::tools::spy
