#pragma once
// JSON text read into a flat tree, fast: for files the fleet reads by the thousand
// (profile.json, whose four 100 × 100 rainflow matrices are 40 000 numbers), where Qt's
// reader takes 1.9 ms a profile. RFC 8259 JSON; numbers to the nearest double (std::from_chars,
// as Qt's reader gives them, a whole number beyond 64 bits too); strings with their escapes
// decoded to UTF-8. No more than kMaxDepth arrays and objects inside each other.
//
// parseJsonTree returns false for text that is not such JSON; the caller then asks
// parseJsonObject (json_object.h) for the error with its line.

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ridescope::json {

inline constexpr int kMaxDepth = 512;

enum class Type : std::uint8_t { Null, False, True, Number, String, Array, Object };

class Tree;

// A value of a Tree (valid while the Tree and the text it was read from live).
class Value {
 public:
  Value(const Tree& tree, std::uint32_t index) : tree_(&tree), index_(index) {}

  Type type() const;
  bool isObject() const { return type() == Type::Object; }
  bool isArray() const { return type() == Type::Array; }
  bool isNumber() const { return type() == Type::Number; }
  bool isString() const { return type() == Type::String; }
  bool isBool() const { return type() == Type::True || type() == Type::False; }
  bool boolean() const { return type() == Type::True; }
  double number() const;        // a Number's
  std::string_view text() const;  // a String's
  std::uint32_t size() const;   // an Array's elements, an Object's members

  // An Object's member `key` (the first of that name), if it has one.
  std::optional<Value> member(std::string_view key) const;
  // An Array's elements, an Object's members (key, value) in their order, by callback.
  template <typename F>
  void forEachElement(F&& f) const;
  template <typename F>
  void forEachMember(F&& f) const;

 private:
  const Tree* tree_;
  std::uint32_t index_;
};

class Tree {
 public:
  Value root() const { return Value(*this, 0); }

  // One value, as the parser lays them out.
  struct Node {
    Type type = Type::Null;
    std::uint32_t size = 0;  // elements or members
    std::uint32_t end = 0;   // the index after this node's subtree
    double number = 0.0;
    std::string_view text;   // a String's (and an object member's key, a String node)
  };

 private:
  friend class Value;
  friend bool parseJsonTree(std::string_view text, Tree& tree);
  std::vector<Node> nodes_;  // pre-order; an Object's members as key node, value subtree
  std::deque<std::string> decoded_;  // strings with escapes, decoded
};

// Reads `text` into `tree` (its nodes reused). false: not JSON, or nested too deep.
bool parseJsonTree(std::string_view text, Tree& tree);

inline Type Value::type() const { return tree_->nodes_[index_].type; }
inline double Value::number() const { return tree_->nodes_[index_].number; }
inline std::string_view Value::text() const { return tree_->nodes_[index_].text; }
inline std::uint32_t Value::size() const { return tree_->nodes_[index_].size; }

template <typename F>
void Value::forEachElement(F&& f) const {
  std::uint32_t i = index_ + 1;
  for (std::uint32_t k = 0; k < size(); ++k) {
    f(Value(*tree_, i));
    i = tree_->nodes_[i].end;
  }
}

template <typename F>
void Value::forEachMember(F&& f) const {
  std::uint32_t i = index_ + 1;
  for (std::uint32_t k = 0; k < size(); ++k) {
    f(tree_->nodes_[i].text, Value(*tree_, i + 1));
    i = tree_->nodes_[i + 1].end;
  }
}

}  // namespace ridescope::json
