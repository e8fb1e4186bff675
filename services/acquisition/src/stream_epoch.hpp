// The epoch of a source's stream. A stream is (source_id, epoch) (idl/grindid.idl): every start
// of a source publishes a new epoch in every sample, truth and status, so the logger stores a
// restarted source (seq again from 0) as a second stream and an estimator starts fresh filters
// for it. The rule (also in the README, "Streams and epochs"):
//  * live sources (netft, stream, live): the start time, UTC microseconds since 1970: every
//    start is a new epoch;
//  * replay: the recording's own epoch when it is a grindid export with an `epoch` column
//    (io/epoch_column.hpp), so an exported stream replays as that stream; otherwise a hash of
//    the recording's bytes, so replaying the same file again is the same stream and is stored
//    once (its samples are duplicates of the first replay's);
//  * sim: a hash of the simulation config (seed included), deterministic for the same reason.
// Hashes are 64-bit FNV-1a cut to 63 bits, so every epoch fits SQLite's signed INTEGER; 0 is
// never chosen (rows recorded before epochs existed have epoch 0).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "acquisition_options.hpp"
#include "grindid/sim/simulation_config.hpp"

namespace grindid::acquisition {

// The epoch of the stream the options' source publishes when started at `start`. Throws
// std::runtime_error when a replay's recording cannot be read, io::CsvError when its epoch
// column is bad.
std::uint64_t stream_epoch(const AcquisitionOptions& options,
                           std::chrono::system_clock::time_point start);

std::uint64_t start_time_epoch(std::chrono::system_clock::time_point start);
std::uint64_t recording_epoch(const std::string& path);  // the hash of the bytes
// The epoch column's epoch, else recording_epoch.
std::uint64_t replay_epoch(const std::string& path);
std::uint64_t simulation_epoch(const sim::SimulationConfig& config);

}  // namespace grindid::acquisition
