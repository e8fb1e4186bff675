// A bench-only wire type: a fixed-size batch of N contact samples (the fields of
// ContactSampleV3_, the source id as a fixed char array), plain (no pointer, no variable part), so
// Fast DDS can share it between processes of one host (data-sharing) and loan it to the writer.
// Not in idl/grindid.idl on purpose: it measures what batching and data-sharing could give the
// sample topic before the real batched types are designed. Serialised as the raw bytes of the
// struct behind a little-endian CDR encapsulation header, so writer and reader must run on one
// kind of host (they do: one machine).
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstring>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <new>
#include <string>

namespace grindid::bench {

// 4-byte packing: Fast DDS places a plain sample 4 bytes into its payload (after the
// encapsulation header), so a member of 8-byte alignment could not rely on it.
#pragma pack(push, 4)
struct PlainPoint {
  std::uint64_t seq;
  double stamp_s;
  double penetration_m;
  double velocity_mps;
  double force_n;
  double power_setpoint_w;
  double utc_s;
  std::uint32_t in_contact;
};

template <std::size_t N>
struct PlainBatch {
  char source_id[64];  // string<64> on the real type
  std::uint64_t epoch;
  std::uint32_t count;  // points in use (the last batch of a stream may be short)
  PlainPoint points[N];
};
#pragma pack(pop)

template <std::size_t N>
class PlainBatchType : public eprosima::fastdds::dds::TopicDataType {
 public:
  using Sample = PlainBatch<N>;
  static constexpr std::uint32_t kHeaderBytes = 4;

  PlainBatchType() {
    setName(("grindid_bench::PlainBatch" + std::to_string(N) + "_").c_str());
    m_typeSize = static_cast<std::uint32_t>(sizeof(Sample)) + kHeaderBytes;
    m_isGetKeyDefined = false;
  }

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    if (payload->max_size < m_typeSize) return false;
    payload->data[0] = 0;
    payload->data[1] = 1;  // CDR_LE
    payload->data[2] = payload->data[3] = 0;
    std::memcpy(payload->data + kHeaderBytes, data, sizeof(Sample));
    payload->length = m_typeSize;
    payload->encapsulation = CDR_LE;
    return true;
  }

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    if (payload->length < m_typeSize) return false;  // not one of ours: refused, never cut
    std::memcpy(data, payload->data + kHeaderBytes, sizeof(Sample));
    return true;
  }

  std::function<std::uint32_t()> getSerializedSizeProvider(void*) override {
    return [size = m_typeSize] { return size; };
  }
  void* createData() override { return new Sample(); }
  void deleteData(void* data) override { delete static_cast<Sample*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
  bool is_bounded() const override { return true; }
  bool is_plain() const override { return true; }
  bool construct_sample(void* memory) const override {
    new (memory) Sample();
    return true;
  }
};

}  // namespace grindid::bench
