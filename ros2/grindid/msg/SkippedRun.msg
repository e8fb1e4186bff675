# Samples an estimator answered without an update: seqs first_seq .. first_seq + count - 1.
# Wire type grindid::msg::dds_::SkippedRun_ (idl/grindid.idl).
uint64 first_seq
uint64 count
uint32 flags                # EstimateFlag bits shared by the whole run
