// A DataWriter of one message type, created from an XML profile, with back-pressure aware writes.
#pragma once

#include <chrono>
#include <string>

#include "grindid/dds/ack_deadline.hpp"
#include "grindid/dds/checked.hpp"
#include "grindid/dds/error.hpp"
#include "grindid/dds/matching.hpp"
#include "grindid/dds/participant.hpp"

namespace grindid::dds {

// Throws DdsError for a write that failed for another reason than a full history.
void throw_write_error(const fdds::DataWriter* writer, const ReturnCode& code);
bool wait_for_acknowledgments_until(fdds::DataWriter* writer, AckDeadline& deadline);
// Empties the writer's history, then deletes it. Fast DDS 2.9 releases the samples of a deleted
// writer without its lock while the periodic heartbeat (armed as long as a reader has not
// acknowledged everything) may still walk them: that thread was seen spinning at 100 % CPU in
// StatefulWriter::add_gaps_for_holes_in_history_ for minutes while delete_datawriter waited for
// it. clear_history removes the samples under the writer's lock first, so nothing is left to
// walk and a writer with unacknowledged samples is deleted at once.
void delete_writer(fdds::Publisher* publisher, fdds::DataWriter* writer);

template <class Msg>
class TypedWriter {
 public:
  // adjust (when set) changes the profile's QoS first (see create_datawriter_checked).
  TypedWriter(Participant& participant, const std::string& profile,
              const std::string& topic = MessageTraits<Msg>::topic,
              const WriterQosAdjustment& adjust = {})
      : participant_(participant),
        writer_(create_datawriter_checked(participant.publisher(), participant.topic<Msg>(topic),
                                          profile, adjust)) {}
  ~TypedWriter() { delete_writer(participant_.publisher(), writer_); }
  TypedWriter(const TypedWriter&) = delete;
  TypedWriter& operator=(const TypedWriter&) = delete;

  // Publishes one sample. False when a reliable KEEP_ALL history stayed full for the profile's
  // max_blocking_time (a reader is behind); the sample was not published and may be retried.
  bool try_write(const Msg& sample) {
    const auto code = writer_->write(const_cast<Msg*>(&sample), fdds::HANDLE_NIL);
    if (code == ReturnCode::RETCODE_OK) return true;
    if (code == ReturnCode::RETCODE_TIMEOUT) return false;
    throw_write_error(writer_, code);
    return false;
  }

  // Retries while the history is full, until written or keep_waiting says stop (returns false).
  bool write(const Msg& sample, const KeepWaiting& keep_waiting = {}) {
    while (!try_write(sample)) {
      if (keep_waiting && !keep_waiting()) return false;
    }
    return true;
  }

  std::size_t matched_readers() const { return dds::matched_readers(writer_); }
  bool wait_for_readers(std::size_t count, std::chrono::milliseconds timeout,
                        const KeepWaiting& keep_waiting = {}) const {
    return wait_for_matched_readers(writer_, count, timeout, keep_waiting);
  }
  // True once every matched reliable reader acknowledged everything written so far.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count();
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
               static_cast<std::int32_t>(ns / 1000000000),
               static_cast<std::uint32_t>(ns % 1000000000))) == ReturnCode::RETCODE_OK;
  }

  // The same, waiting in slices until the shared deadline has passed, so a stop requested
  // meanwhile cuts the wait short.
  bool wait_for_acknowledgments(AckDeadline& deadline) {
    return wait_for_acknowledgments_until(writer_, deadline);
  }

  fdds::DataWriter* get() const { return writer_; }

 private:
  Participant& participant_;
  fdds::DataWriter* writer_;
};

}  // namespace grindid::dds
