#include "grindid/store/store_uri.hpp"

#include <libpq-fe.h>

#include <cctype>
#include <memory>
#include <set>

#include "grindid/store/database.hpp"

namespace grindid::store {
namespace {

bool starts_with(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

// The keyword before the first '=' of a "key=value" text, or empty when the text does not start
// like one.
std::string leading_keyword(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  const std::size_t begin = i;
  while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_'))
    ++i;
  const std::size_t end = i;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  if (end == begin || i >= text.size() || text[i] != '=') return {};
  return text.substr(begin, end - begin);
}

bool is_libpq_keyword(const std::string& keyword) {
  static const std::set<std::string> kKeywords = [] {
    std::set<std::string> keywords;
    std::unique_ptr<PQconninfoOption, decltype(&PQconninfoFree)> defaults(PQconndefaults(),
                                                                          &PQconninfoFree);
    for (auto* option = defaults.get(); option && option->keyword; ++option) {
      keywords.insert(option->keyword);
    }
    return keywords;
  }();
  return kKeywords.count(keyword) > 0;
}

// Parses with libpq itself, so what is accepted here is what PQconnectdb will accept.
StoreUri postgres_uri(const std::string& text) {
  char* error = nullptr;
  std::unique_ptr<PQconninfoOption, decltype(&PQconninfoFree)> options(
      PQconninfoParse(text.c_str(), &error), &PQconninfoFree);
  if (!options) {
    std::string message = error ? error : "out of memory";
    PQfreemem(error);
    while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
      message.pop_back();
    throw StoreError("not a valid PostgreSQL connection string: " + message);
  }
  std::string user, host, port, dbname;
  for (auto* option = options.get(); option->keyword; ++option) {
    if (!option->val || !*option->val) continue;
    const std::string keyword = option->keyword;
    if (keyword == "password") {
      throw StoreError(
          "the PostgreSQL connection string holds a password: put it in ~/.pgpass (or the file "
          "PGPASSFILE names) instead, so it appears on no command line and in no log");
    }
    if (keyword == "user") user = option->val;
    if (keyword == "host" || (keyword == "hostaddr" && host.empty())) host = option->val;
    if (keyword == "port") port = option->val;
    if (keyword == "dbname") dbname = option->val;
  }
  std::string display = "postgresql://";
  if (!user.empty()) display += user + "@";
  display += host;
  if (!port.empty()) display += ":" + port;
  if (!dbname.empty()) display += "/" + dbname;
  return {StoreUri::Kind::kPostgres, text, display};
}

}  // namespace

StoreUri parse_store_uri(const std::string& text) {
  if (text.empty()) throw StoreError("no database given (a file, sqlite:FILE or postgresql://...)");
  if (starts_with(text, "sqlite:")) {
    const std::string path = text.substr(7);
    if (path.empty()) throw StoreError("'" + text + "': no file name after sqlite:");
    return {StoreUri::Kind::kSqlite, path, path};
  }
  if (starts_with(text, "postgresql://") || starts_with(text, "postgres://")) {
    return postgres_uri(text);
  }
  if (const auto scheme_end = text.find("://"); scheme_end != std::string::npos) {
    const std::string scheme = text.substr(0, scheme_end);
    bool word = !scheme.empty();
    for (char c : scheme) word = word && (std::isalnum(static_cast<unsigned char>(c)) || c == '+');
    if (word) {
      throw StoreError("'" + scheme + "://': unknown database scheme (sqlite:FILE, FILE, " +
                       "postgresql:// or a libpq key=value string)");
    }
  }
  if (is_libpq_keyword(leading_keyword(text))) return postgres_uri(text);
  return {StoreUri::Kind::kSqlite, text, text};
}

}  // namespace grindid::store
