#include "grindid/dds/typed_writer.hpp"

namespace grindid::dds {

void throw_write_error(const fdds::DataWriter* writer, const ReturnCode& code) {
  throw DdsError("write on topic '" + writer->get_topic()->get_name() +
                 "' failed with return code " + std::to_string(code()));
}

}  // namespace grindid::dds
