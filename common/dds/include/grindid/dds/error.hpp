// The one exception type of grindid_dds: a middleware call failed; what() names the call and
// entity.
#pragma once

#include <stdexcept>
#include <string>

namespace grindid::dds {

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace grindid::dds
