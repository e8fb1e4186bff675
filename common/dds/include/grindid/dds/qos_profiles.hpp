// Names of the Fast DDS XML profiles in configs/qos.xml and how the file is found and loaded.
#pragma once

#include <string>
#include <vector>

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
inline constexpr const char* kContactModelWriterProfile = "grindid_contact_model_writer";
// A controller picks: the latest model only (best effort) or every one (reliable).
inline constexpr const char* kContactModelReaderProfile = "grindid_contact_model_reader";
inline constexpr const char* kContactModelReliableReaderProfile =
    "grindid_contact_model_reliable_reader";
inline constexpr const char* kAdvisoriesWriterProfile = "grindid_advisories_writer";
inline constexpr const char* kAdvisoriesReaderProfile = "grindid_advisories_reader";

// Where the profiles file is looked for when neither --qos, dds.qos_file nor
// FASTRTPS_DEFAULT_PROFILES_FILE names one, first found wins (<exe> = the executable's folder):
//   <exe>/../etc/grindid/qos.xml     install under a prefix (/opt/grindid), or the build tree
//   /etc/grindid/qos.xml             the machine's copy of a /usr install (the .deb)
//   <exe>/../share/grindid/qos.xml   the copy every install ships unchanged
std::vector<std::string> qos_search_path();

// The first existing file of qos_search_path(); DdsError listing the places searched otherwise.
std::string default_qos_file();

// Picks the profiles file: --qos, else the config's dds.qos_file, else the environment's
// FASTRTPS_DEFAULT_PROFILES_FILE, else default_qos_file(). Empty arguments mean "not given".
std::string resolve_qos_file(const std::string& from_cli, const std::string& from_config);

// Loads the profiles into the participant factory. Throws DdsError naming the file when it is
// missing or Fast DDS rejects it. Loading the same file twice is harmless.
void load_qos_profiles(const std::string& path);

}  // namespace grindid::dds
