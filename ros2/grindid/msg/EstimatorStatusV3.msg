# About 1 Hz from every estimator. Topic /grindid/estimator_status.
string<=64 estimator_id
string<=64 algorithm
string<=64 source_id        # the stream this estimator follows (empty until the first sample)
uint64 epoch                # of that stream (0 until the first sample)
uint64 updates
uint64 skipped
uint64 rejected
uint64 repaired
uint64 reopened             # detected changes and new contacts that widened the covariance
uint64 samples_received
uint64 samples_missed       # seq gaps seen in the stream (reliable QoS: should stay 0)
string<=256 config_summary
bool finished               # the stream finished and every sample was answered
