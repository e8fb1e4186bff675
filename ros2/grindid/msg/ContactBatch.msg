# Consecutive samples of one stream: point i is sample seq first_seq + i.
# Wire type grindid::msg::dds_::ContactBatch_ (idl/grindid.idl), topic /grindid/contact_samples.
string<=64 source_id        # with epoch names the stream
uint64 epoch                # the source's start, < 2^63
uint64 first_seq            # seq of points[0]
ContactPoint[<=256] points
