# What one estimator answered to (part of) one ContactBatch: every sample is either in estimates
# or in one of the skipped runs.
# Wire type grindid::msg::dds_::EstimateBatch_ (idl/grindid.idl), topic /grindid/estimates.
string<=64 estimator_id
string<=64 algorithm        # ukf, ukf-n, rls, rls-log
string<=64 source_id        # the stream answered: (source_id, epoch)
uint64 epoch
EstimatePoint[<=256] estimates
SkippedRun[<=256] skipped
