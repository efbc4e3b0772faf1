#include "importers/json_tree.h"

#include <algorithm>
#include <charconv>
#include <system_error>

namespace ridescope::json {

std::optional<Value> Value::member(std::string_view key) const {
  if (!isObject()) return std::nullopt;
  std::uint32_t i = index_ + 1;
  for (std::uint32_t k = 0; k < size(); ++k) {
    if (tree_->nodes_[i].text == key) return Value(*tree_, i + 1);
    i = tree_->nodes_[i + 1].end;
  }
  return std::nullopt;
}

namespace {

class Parser {
 public:
  Parser(std::string_view text, std::vector<Tree::Node>& nodes, std::deque<std::string>& decoded)
      : p_(text.data()), end_(text.data() + text.size()), nodes_(nodes), decoded_(decoded) {}

  bool document() {
    skipSpace();
    if (!value(0)) return false;
    skipSpace();
    return p_ == end_;
  }

 private:
  void skipSpace() {
    while (p_ != end_ && (*p_ == ' ' || *p_ == '\n' || *p_ == '\r' || *p_ == '\t')) ++p_;
  }
  bool literal(std::string_view word) {
    if (static_cast<std::size_t>(end_ - p_) < word.size() || std::string_view(p_, word.size()) != word) return false;
    p_ += word.size();
    return true;
  }
  static bool digit(char c) { return c >= '0' && c <= '9'; }

  std::uint32_t add(Type type) {
    nodes_.emplace_back().type = type;
    return static_cast<std::uint32_t>(nodes_.size() - 1);
  }
  void close(std::uint32_t node) { nodes_[node].end = static_cast<std::uint32_t>(nodes_.size()); }

  bool value(int depth) {
    if (p_ == end_) return false;
    switch (*p_) {
      case '{': return object(depth + 1);
      case '[': return array(depth + 1);
      case '"': {
        const std::uint32_t n = add(Type::String);
        if (!string(nodes_[n].text)) return false;
        close(n);
        return true;
      }
      case 't': return literal("true") && (close(add(Type::True)), true);
      case 'f': return literal("false") && (close(add(Type::False)), true);
      case 'n': return literal("null") && (close(add(Type::Null)), true);
      default: return number();
    }
  }

  bool object(int depth) {
    if (depth > kMaxDepth) return false;
    const std::uint32_t n = add(Type::Object);
    ++p_;  // {
    skipSpace();
    if (p_ != end_ && *p_ == '}') {
      ++p_;
      close(n);
      return true;
    }
    for (;;) {
      skipSpace();
      if (p_ == end_ || *p_ != '"') return false;
      const std::uint32_t key = add(Type::String);
      if (!string(nodes_[key].text)) return false;
      close(key);
      skipSpace();
      if (p_ == end_ || *p_ != ':') return false;
      ++p_;
      skipSpace();
      if (!value(depth)) return false;
      ++nodes_[n].size;
      skipSpace();
      if (p_ == end_) return false;
      if (*p_ == '}') {
        ++p_;
        close(n);
        return true;
      }
      if (*p_++ != ',') return false;
    }
  }

  bool array(int depth) {
    if (depth > kMaxDepth) return false;
    const std::uint32_t n = add(Type::Array);
    ++p_;  // [
    skipSpace();
    if (p_ != end_ && *p_ == ']') {
      ++p_;
      close(n);
      return true;
    }
    for (;;) {
      skipSpace();
      if (!value(depth)) return false;
      ++nodes_[n].size;
      skipSpace();
      if (p_ == end_) return false;
      if (*p_ == ']') {
        ++p_;
        close(n);
        return true;
      }
      if (*p_++ != ',') return false;
    }
  }

  // RFC 8259's number grammar checked, then read by from_chars: the nearest double.
  bool number() {
    const char* begin = p_;
    if (p_ != end_ && *p_ == '-') ++p_;
    if (p_ == end_ || !digit(*p_)) return false;
    if (*p_ == '0') {
      ++p_;
    } else {
      while (p_ != end_ && digit(*p_)) ++p_;
    }
    if (p_ != end_ && *p_ == '.') {
      ++p_;
      if (p_ == end_ || !digit(*p_)) return false;
      while (p_ != end_ && digit(*p_)) ++p_;
    }
    bool negative_exponent = false;
    if (p_ != end_ && (*p_ == 'e' || *p_ == 'E')) {
      ++p_;
      if (p_ != end_ && (*p_ == '+' || *p_ == '-')) negative_exponent = *p_++ == '-';
      if (p_ == end_ || !digit(*p_)) return false;
      while (p_ != end_ && digit(*p_)) ++p_;
    }
    double v = 0.0;
    const char* digits = *begin == '-' ? begin + 1 : begin;
    if (p_ - digits <= 15 && std::all_of(digits, p_, digit)) {
      // A whole number of at most 15 digits (a matrix's are nearly all such): exact in a
      // double as it is summed, the double from_chars would give.
      std::int64_t whole = 0;
      for (const char* d = digits; d != p_; ++d) whole = whole * 10 + (*d - '0');
      v = static_cast<double>(whole);
      if (digits != begin) v = -v;
      const std::uint32_t n = add(Type::Number);
      nodes_[n].number = v;
      close(n);
      return true;
    }
    const auto [stop, error] = std::from_chars(begin, p_, v);
    if (stop != p_) return false;
    if (error == std::errc::result_out_of_range) {
      if (!negative_exponent) return false;  // beyond a double's range
      v = *begin == '-' ? -0.0 : 0.0;        // below the smallest double: 0, as strtod gives
    } else if (error != std::errc()) {
      return false;
    }
    const std::uint32_t n = add(Type::Number);
    nodes_[n].number = v;
    close(n);
    return true;
  }

  static int hex(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }
  bool hex4(unsigned& out) {
    if (end_ - p_ < 4) return false;
    out = 0;
    for (int k = 0; k < 4; ++k) {
      const int h = hex(*p_++);
      if (h < 0) return false;
      out = out * 16 + static_cast<unsigned>(h);
    }
    return true;
  }
  static void utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  // A string at p_ ('"'): its text in the input where it has no escapes, else decoded.
  bool string(std::string_view& text) {
    ++p_;  // "
    const char* begin = p_;
    while (p_ != end_ && *p_ != '"' && *p_ != '\\') {
      if (static_cast<unsigned char>(*p_) < 0x20) return false;
      ++p_;
    }
    if (p_ == end_) return false;
    if (*p_ == '"') {
      text = std::string_view(begin, static_cast<std::size_t>(p_ - begin));
      ++p_;
      return true;
    }
    std::string out(begin, static_cast<std::size_t>(p_ - begin));
    while (p_ != end_ && *p_ != '"') {
      const char c = *p_++;
      if (static_cast<unsigned char>(c) < 0x20) return false;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (p_ == end_) return false;
      switch (*p_++) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned cp = 0;
          if (!hex4(cp)) return false;
          if (cp >= 0xD800 && cp < 0xDC00) {  // a high surrogate: its low one must follow
            unsigned low = 0;
            if (end_ - p_ < 2 || p_[0] != '\\' || p_[1] != 'u') return false;
            p_ += 2;
            if (!hex4(low) || low < 0xDC00 || low >= 0xE000) return false;
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          } else if (cp >= 0xDC00 && cp < 0xE000) {
            return false;  // a low surrogate alone
          }
          utf8(out, cp);
          break;
        }
        default: return false;
      }
    }
    if (p_ == end_) return false;
    ++p_;  // "
    decoded_.push_back(std::move(out));
    text = decoded_.back();
    return true;
  }

  const char* p_;
  const char* end_;
  std::vector<Tree::Node>& nodes_;
  std::deque<std::string>& decoded_;
};

}  // namespace

bool parseJsonTree(std::string_view text, Tree& tree) {
  tree.nodes_.clear();
  tree.decoded_.clear();
  return Parser(text, tree.nodes_, tree.decoded_).document();
}

}  // namespace ridescope::json
