#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lockstep::net {

/// A parsed JSON value (the wire format's messages are small JSON objects).
class Json {
 public:
  enum class Type : std::uint8_t { Null, Bool, Number, String, Array, Object };

  Json() = default;
  [[nodiscard]] Type type() const { return type_; }
  [[nodiscard]] bool isNull() const { return type_ == Type::Null; }
  /// The member `key` of an object, or null when there is none (or this is no object).
  [[nodiscard]] const Json* find(std::string_view key) const;
  /// The elements of an array (empty for anything else).
  [[nodiscard]] const std::vector<Json>& items() const { return items_; }
  /// The members of an object in their order (empty for anything else).
  [[nodiscard]] const std::vector<std::pair<std::string, Json>>& members() const {
    return members_;
  }
  [[nodiscard]] std::optional<double> number() const;
  [[nodiscard]] std::optional<std::string_view> string() const;
  [[nodiscard]] std::optional<bool> boolean() const;

  /// Parses one JSON text (surrounding white space allowed); nothing when it is not valid
  /// JSON or nests deeper than `maxDepth`. `error` (when given) says where it went wrong.
  static std::optional<Json> parse(std::string_view text, std::string* error = nullptr,
                                   int maxDepth = 32);

 private:
  friend class JsonParser;
  Type type_ = Type::Null;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<Json> items_;
  std::vector<std::pair<std::string, Json>> members_;
};

/// `s` as a JSON string literal, with its quotes.
std::string jsonQuote(std::string_view s);
/// `d` as a JSON number that reads back as exactly the same double (shortest such text);
/// infinities and NaN, which JSON lacks, as 1e999 / -1e999 / null.
std::string jsonExact(double d);

}  // namespace lockstep::net
