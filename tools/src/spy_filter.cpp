#include "spy_filter.hpp"

#include <cctype>
#include <cstdlib>
#include <vector>

namespace escort::tools::spy {

using Json = nlohmann::ordered_json;

namespace {

const Json* lookupIn(const Json& j, const std::vector<std::string>& segs, std::size_t i) {
  if (i == segs.size()) return &j;
  if (j.is_array()) {
    const std::string& s = segs[i];
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) return nullptr;
    const auto n = std::strtoull(s.c_str(), nullptr, 10);
    return n < j.size() ? lookupIn(j[n], segs, i + 1) : nullptr;
  }
  if (!j.is_object()) return nullptr;
  // Longest key first: toJson(Params) has keys with dots ("weights.distance").
  for (std::size_t end = segs.size(); end > i; --end) {
    std::string key = segs[i];
    for (std::size_t k = i + 1; k < end; ++k) key += "." + segs[k];
    if (auto it = j.find(key); it != j.end())
      if (const Json* r = lookupIn(*it, segs, end)) return r;
  }
  return nullptr;
}

enum class Tok { END, NUMBER, STRING, NAME, LPAREN, RPAREN, NOT, AND, OR, EQ, NE, LT, LE, GT, GE };

struct Token {
  Tok kind = Tok::END;
  std::string text;
  double number = 0;
  std::size_t pos = 0;
};

std::vector<Token> tokenize(const std::string& s) {
  std::vector<Token> out;
  std::size_t i = 0;
  auto isName = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; };
  while (true) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    Token t;
    t.pos = i;
    if (i == s.size()) {
      out.push_back(t);
      return out;
    }
    const char c = s[i];
    const auto two = s.substr(i, 2);
    if (two == "&&" || two == "||" || two == "==" || two == "!=" || two == "<=" || two == ">=") {
      t.kind = two == "&&"   ? Tok::AND
               : two == "||" ? Tok::OR
               : two == "==" ? Tok::EQ
               : two == "!=" ? Tok::NE
               : two == "<=" ? Tok::LE
                             : Tok::GE;
      i += 2;
    } else if (c == '(' || c == ')' || c == '!' || c == '<' || c == '>') {
      t.kind = c == '(' ? Tok::LPAREN : c == ')' ? Tok::RPAREN : c == '!' ? Tok::NOT : c == '<' ? Tok::LT : Tok::GT;
      ++i;
    } else if (c == '"' || c == '\'') {
      std::size_t j = i + 1;
      while (j < s.size() && s[j] != c) {
        if (s[j] == '\\' && j + 1 < s.size()) ++j;
        t.text += s[j++];
      }
      if (j == s.size()) throw FilterError("unterminated string", i);
      t.kind = Tok::STRING;
      i = j + 1;
    } else if (std::isdigit(static_cast<unsigned char>(c)) ||
               ((c == '-' || c == '+') && i + 1 < s.size() &&
                (std::isdigit(static_cast<unsigned char>(s[i + 1])) || s[i + 1] == '.'))) {
      char* end = nullptr;
      t.number = std::strtod(s.c_str() + i, &end);
      t.kind = Tok::NUMBER;
      i = static_cast<std::size_t>(end - s.c_str());
      if (i < s.size() && (std::isalpha(static_cast<unsigned char>(s[i])) || s[i] == '_'))
        throw FilterError("a number runs into a name", i);
    } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      while (i < s.size() && isName(s[i])) t.text += s[i++];
      if (t.text.back() == '.' || t.text.find("..") != std::string::npos) throw FilterError("bad field name", t.pos);
      t.kind = Tok::NAME;
    } else {
      throw FilterError(std::string("unexpected character '") + c + "'", i);
    }
    out.push_back(t);
  }
}

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> segs;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= path.size(); ++i)
    if (i == path.size() || path[i] == '.') {
      segs.push_back(path.substr(start, i - start));
      start = i + 1;
    }
  return segs;
}

bool truthy(const Json& v) {
  if (v.is_null()) return false;
  if (v.is_boolean()) return v.get<bool>();
  if (v.is_number()) return v.get<double>() != 0;
  if (v.is_string()) return !v.get<std::string>().empty();
  return !v.empty();
}

bool compare(Tok op, const Json& a, const Json& b) {
  if (op == Tok::EQ || op == Tok::NE) {
    bool eq;
    if (a.is_number() && b.is_number())
      eq = a.get<double>() == b.get<double>();
    else
      eq = a == b;
    return op == Tok::EQ ? eq : !eq;
  }
  int c;
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    c = x < y ? -1 : (x > y ? 1 : 0);
  } else if (a.is_string() && b.is_string()) {
    c = a.get<std::string>().compare(b.get<std::string>());
  } else {
    return false;
  }
  return op == Tok::LT ? c < 0 : op == Tok::LE ? c <= 0 : op == Tok::GT ? c > 0 : c >= 0;
}

}  // namespace

Json lookupField(const Json& j, const std::string& path) {
  const Json* r = lookupIn(j, splitPath(path), 0);
  return r ? *r : Json();
}

struct Filter::Node {
  Tok op = Tok::END;  // END: a literal (value) or a field (path non-empty)
  Json value;
  std::string path;
  std::unique_ptr<Node> a, b;

  Json eval(const Json& s) const {
    switch (op) {
      case Tok::END:
        return path.empty() ? value : lookupField(s, path);
      case Tok::NOT:
        return !truthy(a->eval(s));
      case Tok::AND:
        return truthy(a->eval(s)) && truthy(b->eval(s));
      case Tok::OR:
        return truthy(a->eval(s)) || truthy(b->eval(s));
      default:
        return compare(op, a->eval(s), b->eval(s));
    }
  }
};

namespace {

class Parser {
 public:
  explicit Parser(const std::string& s) : toks_(tokenize(s)) {}

  std::unique_ptr<Filter::Node> parseAll() {
    auto n = parseOr();
    if (peek().kind != Tok::END) throw FilterError("expected && or || or the end", peek().pos);
    return n;
  }

 private:
  using NodePtr = std::unique_ptr<Filter::Node>;
  const Token& peek() const { return toks_[i_]; }
  const Token& next() { return toks_[i_++]; }

  static NodePtr binary(Tok op, NodePtr a, NodePtr b) {
    auto n = std::make_unique<Filter::Node>();
    n->op = op;
    n->a = std::move(a);
    n->b = std::move(b);
    return n;
  }
  NodePtr parseOr() {
    auto n = parseAnd();
    while (peek().kind == Tok::OR) {
      next();
      n = binary(Tok::OR, std::move(n), parseAnd());
    }
    return n;
  }
  NodePtr parseAnd() {
    auto n = parseCmp();
    while (peek().kind == Tok::AND) {
      next();
      n = binary(Tok::AND, std::move(n), parseCmp());
    }
    return n;
  }
  NodePtr parseCmp() {
    auto n = parseUnary();
    const Tok k = peek().kind;
    if (k == Tok::EQ || k == Tok::NE || k == Tok::LT || k == Tok::LE || k == Tok::GT || k == Tok::GE) {
      next();
      n = binary(k, std::move(n), parseUnary());
      const Tok k2 = peek().kind;
      if (k2 == Tok::EQ || k2 == Tok::NE || k2 == Tok::LT || k2 == Tok::LE || k2 == Tok::GT || k2 == Tok::GE)
        throw FilterError("comparisons do not chain: use && and parentheses", peek().pos);
    }
    return n;
  }
  NodePtr parseUnary() {
    const Token& t = next();
    auto n = std::make_unique<Filter::Node>();
    switch (t.kind) {
      case Tok::NOT:
        n->op = Tok::NOT;
        n->a = parseUnary();
        return n;
      case Tok::LPAREN: {
        auto inner = parseOr();
        if (peek().kind != Tok::RPAREN) throw FilterError("expected ')'", peek().pos);
        next();
        return inner;
      }
      case Tok::NUMBER:
        n->value = t.number;
        return n;
      case Tok::STRING:
        n->value = t.text;
        return n;
      case Tok::NAME:
        if (t.text == "true" || t.text == "false")
          n->value = t.text == "true";
        else if (t.text != "null")
          n->path = t.text;
        return n;
      default:
        throw FilterError(t.kind == Tok::END ? "unexpected end of the expression" : "expected a field, a value or '('",
                          t.pos);
    }
  }

  std::vector<Token> toks_;
  std::size_t i_ = 0;
};

}  // namespace

Filter::Filter(std::unique_ptr<Node> root) : root_(std::move(root)) {}
Filter::~Filter() = default;
Filter::Filter(Filter&&) noexcept = default;
Filter& Filter::operator=(Filter&&) noexcept = default;

Filter Filter::parse(const std::string& expression) { return Filter(Parser(expression).parseAll()); }

bool Filter::matches(const Json& sample) const { return truthy(root_->eval(sample)); }

}  // namespace escort::tools::spy
