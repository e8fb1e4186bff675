#include "interface_fields.hpp"

#include <algorithm>
#include <cctype>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace grindid::test {
namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

// The IDL without comments, with line numbers kept (block comments keep their newlines).
std::string strip_idl_comments(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "//") == 0) {
      while (i < text.size() && text[i] != '\n') ++i;
      if (i < text.size()) out += '\n';
    } else if (text.compare(i, 2, "/*") == 0) {
      const auto end = text.find("*/", i + 2);
      const auto stop = end == std::string::npos ? text.size() : end + 2;
      out += std::string(std::count(text.begin() + i, text.begin() + stop, '\n'), '\n');
      i = stop - 1;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::string ros_name(const std::string& idl_name) {
  return !idl_name.empty() && idl_name.back() == '_' ? idl_name.substr(0, idl_name.size() - 1)
                                                     : idl_name;
}

const std::map<std::string, std::string>& primitive_types() {
  static const std::map<std::string, std::string> types = {{"boolean", "bool"},
                                                           {"octet", "byte"},
                                                           {"char", "char"},
                                                           {"short", "int16"},
                                                           {"unsigned short", "uint16"},
                                                           {"long", "int32"},
                                                           {"unsigned long", "uint32"},
                                                           {"long long", "int64"},
                                                           {"unsigned long long", "uint64"},
                                                           {"float", "float32"},
                                                           {"double", "float64"},
                                                           {"string", "string"},
                                                           {"int8", "int8"},
                                                           {"uint8", "uint8"},
                                                           {"int16", "int16"},
                                                           {"uint16", "uint16"},
                                                           {"int32", "int32"},
                                                           {"uint32", "uint32"},
                                                           {"int64", "int64"},
                                                           {"uint64", "uint64"}};
  return types;
}

struct IdlContext {
  std::map<std::string, std::vector<std::string>> enums;  // name -> enumerators in order
  std::set<std::string> structs;
};

std::string map_idl_type(const std::string& raw, const IdlContext& context, int line) {
  const std::string type = std::regex_replace(trim(raw), std::regex("\\s+"), " ");
  std::smatch match;
  if (std::regex_match(type, match, std::regex("sequence\\s*<\\s*(.+?)\\s*(,\\s*(\\d+))?\\s*>"))) {
    const std::string element = map_idl_type(match[1], context, line);
    return match[3].matched ? element + "[<=" + match[3].str() + "]" : element + "[]";
  }
  if (std::regex_match(type, match, std::regex("string\\s*<\\s*(\\d+)\\s*>")))
    return "string<=" + match[1].str();
  if (const auto found = primitive_types().find(type); found != primitive_types().end())
    return found->second;
  if (context.enums.count(type)) return "uint32";
  if (context.structs.count(type)) return ros_name(type);
  throw std::runtime_error("IDL line " + std::to_string(line) + ": type '" + type +
                           "' not understood");
}

}  // namespace

std::map<std::string, MessageFields> parse_idl_structs(const std::string& idl_text) {
  const std::string text = strip_idl_comments(idl_text);
  IdlContext context;
  std::map<std::string, MessageFields> messages;
  std::istringstream lines(text);
  std::string line_text;
  int line = 0;
  std::string current;  // the struct being read, empty outside one
  std::set<std::string> enums_used;
  while (std::getline(lines, line_text)) {
    ++line;
    std::string statement =
        trim(std::regex_replace(line_text, std::regex("@\\w+(\\([^)]*\\))?"), ""));
    if (statement.empty()) continue;
    std::smatch match;
    if (current.empty()) {
      if (std::regex_match(statement, match, std::regex("enum\\s+(\\w+)\\s*\\{(.*)\\}\\s*;"))) {
        std::vector<std::string> names;
        std::stringstream items(match[2].str());
        std::string item;
        while (std::getline(items, item, ',')) {
          if (!trim(item).empty()) names.push_back(trim(item));
        }
        context.enums[match[1]] = names;
      } else if (std::regex_match(statement, match, std::regex("struct\\s+(\\w+)\\s*\\{"))) {
        current = match[1];
        context.structs.insert(current);
        messages[ros_name(current)];
        enums_used.clear();
      } else if (!std::regex_match(statement, std::regex("(module\\s+\\w+\\s*\\{|\\}\\s*;)"))) {
        throw std::runtime_error("IDL line " + std::to_string(line) + ": '" + statement +
                                 "' not understood");
      }
      continue;
    }
    auto& message = messages[ros_name(current)];
    if (std::regex_match(statement, std::regex("\\}\\s*;"))) {
      for (const auto& enum_name : enums_used) {
        const auto& names = context.enums.at(enum_name);
        for (std::size_t i = 0; i < names.size(); ++i)
          message.constants.push_back({"uint32", names[i], std::to_string(i)});
      }
      current.clear();
      continue;
    }
    if (!std::regex_match(statement, match,
                          std::regex("(.+?)\\s+(\\w+)\\s*(\\[\\s*(\\d+)\\s*\\])?\\s*;"))) {
      throw std::runtime_error("IDL line " + std::to_string(line) + ": member '" + statement +
                               "' not understood");
    }
    std::string type = map_idl_type(match[1], context, line);
    if (context.enums.count(trim(match[1]))) enums_used.insert(trim(match[1]));
    if (match[4].matched) type += "[" + match[4].str() + "]";
    message.fields.push_back({type, match[2]});
  }
  if (!current.empty()) throw std::runtime_error("IDL: struct " + current + " never closed");
  return messages;
}

MessageFields parse_msg(const std::string& msg_text) {
  MessageFields message;
  std::istringstream lines(msg_text);
  std::string line_text;
  int line = 0;
  while (std::getline(lines, line_text)) {
    ++line;
    const std::string statement = trim(line_text.substr(0, line_text.find('#')));
    if (statement.empty()) continue;
    std::smatch match;
    if (std::regex_match(statement, match,
                         std::regex("(\\S+)\\s+([A-Z][A-Z0-9_]*)\\s*=\\s*(\\S+)"))) {
      message.constants.push_back({match[1], match[2], match[3]});
    } else if (std::regex_match(statement, match, std::regex("(\\S+)\\s+([a-z]\\w*)"))) {
      message.fields.push_back({match[1], match[2]});
    } else {
      throw std::runtime_error(".msg line " + std::to_string(line) + ": '" + statement +
                               "' not understood (defaults are not used here)");
    }
  }
  return message;
}

std::vector<std::string> compare(const MessageFields& idl, const MessageFields& msg) {
  std::vector<std::string> differences;
  const auto show = [](const Field& field) { return field.type + " " + field.name; };
  const std::size_t common = std::min(idl.fields.size(), msg.fields.size());
  for (std::size_t i = 0; i < common; ++i) {
    if (!(idl.fields[i] == msg.fields[i])) {
      differences.push_back("field " + std::to_string(i) + ": IDL '" + show(idl.fields[i]) +
                            "', .msg '" + show(msg.fields[i]) + "'");
    }
  }
  for (std::size_t i = common; i < idl.fields.size(); ++i)
    differences.push_back("field " + std::to_string(i) + " '" + show(idl.fields[i]) +
                          "' only in the IDL");
  for (std::size_t i = common; i < msg.fields.size(); ++i)
    differences.push_back("field " + std::to_string(i) + " '" + show(msg.fields[i]) +
                          "' only in the .msg");
  for (const auto& constant : idl.constants) {
    if (std::find(msg.constants.begin(), msg.constants.end(), constant) == msg.constants.end())
      differences.push_back("constant " + constant.type + " " + constant.name + "=" +
                            constant.value + " (an IDL enumerator) missing from the .msg");
  }
  for (const auto& constant : msg.constants) {
    if (std::find(idl.constants.begin(), idl.constants.end(), constant) == idl.constants.end())
      differences.push_back("constant " + constant.name + " of the .msg is no IDL enumerator");
  }
  return differences;
}

}  // namespace grindid::test
