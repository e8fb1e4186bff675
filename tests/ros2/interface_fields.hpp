// Field lists of idl/grindid.idl and of ros2/grindid/msg/*.msg in one comparable form, so a test
// can tell when the two drift apart. Only what grindid's IDL uses is understood; anything else is
// a std::runtime_error naming the line, so a new IDL construct fails the test instead of passing
// unnoticed.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace grindid::test {

struct Field {
  std::string type;  // in ROS 2 .msg spelling: uint64, float64, string, bool, float64[], ...
  std::string name;
  bool operator==(const Field& other) const { return type == other.type && name == other.name; }
};

struct Constant {
  std::string type, name, value;
  bool operator==(const Constant& other) const {
    return type == other.type && name == other.name && value == other.value;
  }
};

struct MessageFields {
  std::vector<Field> fields;
  std::vector<Constant> constants;  // .msg constants; for the IDL: the enumerators of its enums
};

// Every struct of an IDL text, keyed by its ROS 2 message name (X_ -> X). Enum-typed fields
// become uint32 (an enum is 4 bytes in CDR) and the struct gains the enumerators as constants.
std::map<std::string, MessageFields> parse_idl_structs(const std::string& idl_text);

// One .msg file's text.
MessageFields parse_msg(const std::string& msg_text);

// Human-readable differences between the IDL's and the .msg's view of one message; empty when
// they agree.
std::vector<std::string> compare(const MessageFields& idl, const MessageFields& msg);

}  // namespace grindid::test
