// A foreign samples reader that never acknowledges: the samples profile's reliability and
// durability, but a KEEP_ALL history of a few samples that nothing ever takes from, so it stops
// acknowledging once full (built here, not a grindid service). For the tests of what a writer
// does with a reader that holds its acknowledgements back.
#pragma once

#include <stdexcept>
#include <string>

#include "grindid/dds/checked.hpp"
#include "grindid/dds/matching.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"

namespace grindid::test {

class HostageReader {
 public:
  HostageReader(dds::Participant& participant, int samples) : participant_(participant) {
    namespace fdds = eprosima::fastdds::dds;
    fdds::DataReaderQos qos;
    auto* subscriber = participant.subscriber();
    if (subscriber->get_datareader_qos_from_profile(dds::kSamplesReaderProfile, qos) !=
        dds::ReturnCode::RETCODE_OK) {
      throw std::runtime_error(std::string("no profile ") + dds::kSamplesReaderProfile);
    }
    qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    qos.resource_limits().max_samples = samples;
    qos.resource_limits().max_samples_per_instance = samples;
    qos.resource_limits().allocated_samples = samples;
    reader_ = subscriber->create_datareader(participant.topic<dds::ContactBatchMsg>(), qos);
    if (reader_ == nullptr) throw std::runtime_error("could not create the hostage reader");
  }
  ~HostageReader() { participant_.subscriber()->delete_datareader(reader_); }
  HostageReader(const HostageReader&) = delete;
  HostageReader& operator=(const HostageReader&) = delete;

  std::size_t matched_writers() const { return dds::matched_writers(reader_); }

 private:
  dds::Participant& participant_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace grindid::test
