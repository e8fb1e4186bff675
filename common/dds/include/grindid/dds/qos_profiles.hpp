// Names of the Fast DDS XML profiles in configs/qos.xml and how the file is found and loaded.
#pragma once

#include <string>

namespace grindid::dds {

inline constexpr const char* kParticipantProfile = "grindid_participant";
inline constexpr const char* kSamplesWriterProfile = "grindid_samples_writer";
inline constexpr const char* kSamplesReaderProfile = "grindid_samples_reader";
inline constexpr const char* kEstimatesWriterProfile = "grindid_estimates_writer";
inline constexpr const char* kEstimatesReaderProfile = "grindid_estimates_reader";
inline constexpr const char* kEstimatorStatusWriterProfile = "grindid_estimator_status_writer";
inline constexpr const char* kEstimatorStatusReaderProfile = "grindid_estimator_status_reader";
inline constexpr const char* kSourceStatusWriterProfile = "grindid_source_status_writer";
inline constexpr const char* kSourceStatusReaderProfile = "grindid_source_status_reader";
inline constexpr const char* kSimTruthWriterProfile = "grindid_sim_truth_writer";
inline constexpr const char* kSimTruthReaderProfile = "grindid_sim_truth_reader";

// The qos.xml shipped with the sources (compiled in) or, when that is gone, the installed copy
// next to the executable (<prefix>/share/grindid/qos.xml).
std::string default_qos_file();

// Picks the profiles file: --qos, else the config's dds.qos_file, else the environment's
// FASTRTPS_DEFAULT_PROFILES_FILE, else default_qos_file(). Empty arguments mean "not given".
std::string resolve_qos_file(const std::string& from_cli, const std::string& from_config);

// Loads the profiles into the participant factory. Throws DdsError naming the file when it is
// missing or Fast DDS rejects it. Loading the same file twice is harmless.
void load_qos_profiles(const std::string& path);

}  // namespace grindid::dds
