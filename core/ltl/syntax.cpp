#include "core/ltl/syntax.hpp"

#include <cctype>

namespace lockstep::core::ltl {
namespace {

bool isWordStart(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool isWordChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
bool isNameChar(char c) {
  return isWordChar(c) || c == '.' || c == '-';
}

enum class Tok : std::uint8_t {
  End,
  LParen,
  RParen,
  Comma,
  Not,
  And,
  Or,
  Implies,
  Diamond,
  Box,
  Word,
  Bad
};

struct Token {
  Tok kind = Tok::End;
  std::size_t pos = 0;
  std::string_view text;
};

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) { advance(); }

  SyntaxTree run() {
    int root = parseImplies();
    if (!failed() && tok_.kind != Tok::End)
      fail(tok_.pos, "unexpected " + describe(tok_) + " after the end of the formula");
    if (!failed()) tree_.root = root;
    return std::move(tree_);
  }

 private:
  [[nodiscard]] bool failed() const { return !tree_.errors.empty(); }

  void fail(std::size_t pos, std::string msg) {
    if (!failed()) tree_.errors.push_back({pos, std::move(msg)});
  }

  static std::string describe(const Token& t) {
    switch (t.kind) {
      case Tok::End:
        return "end of formula";
      case Tok::Bad:
        return "character '" + std::string(t.text) + "'";
      default:
        return "'" + std::string(t.text) + "'";
    }
  }

  void skipSpace() {
    while (i_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[i_]))) ++i_;
  }

  void advance() {
    skipSpace();
    tok_ = Token{Tok::End, i_, {}};
    if (i_ >= text_.size()) return;
    const char c = text_[i_];
    auto single = [&](Tok k, std::size_t n) {
      tok_ = Token{k, i_, text_.substr(i_, n)};
      i_ += n;
    };
    const std::string_view rest = text_.substr(i_);
    if (c == '(') return single(Tok::LParen, 1);
    if (c == ')') return single(Tok::RParen, 1);
    if (c == ',') return single(Tok::Comma, 1);
    if (c == '!') return single(Tok::Not, 1);
    if (c == '&') return single(Tok::And, 1);
    if (c == '|') return single(Tok::Or, 1);
    if (rest.starts_with("->")) return single(Tok::Implies, 2);
    if (rest.starts_with("<>")) return single(Tok::Diamond, 2);
    if (rest.starts_with("[]")) return single(Tok::Box, 2);
    if (isWordStart(c)) {
      std::size_t j = i_;
      while (j < text_.size() && isWordChar(text_[j])) ++j;
      return single(Tok::Word, j - i_);
    }
    // One UTF-8 sequence at most, so the message shows a whole character.
    std::size_t n = 1;
    if ((static_cast<unsigned char>(c) & 0xC0) == 0xC0) {
      while (i_ + n < text_.size() && (static_cast<unsigned char>(text_[i_ + n]) & 0xC0) == 0x80 &&
             n < 4)
        ++n;
    }
    single(Tok::Bad, n);
  }

  bool isWord(std::string_view w) const { return tok_.kind == Tok::Word && tok_.text == w; }

  int add(SyntaxNode n) {
    tree_.nodes.push_back(std::move(n));
    return static_cast<int>(tree_.nodes.size() - 1);
  }

  int binary(SyntaxOp op, std::size_t pos, int l, int r) {
    SyntaxNode n;
    n.op = op;
    n.pos = pos;
    n.left = l;
    n.right = r;
    return add(std::move(n));
  }

  // Guards against stack exhaustion on adversarial input.
  struct DepthGuard {
    Parser& p;
    explicit DepthGuard(Parser& parser) : p(parser) {
      if (++p.depth_ > kMaxDepth) p.fail(p.tok_.pos, "formula is nested too deeply");
    }
    ~DepthGuard() { --p.depth_; }
  };
  static constexpr int kMaxDepth = 500;

  int parseImplies() {
    DepthGuard g(*this);
    if (failed()) return -1;
    int l = parseOr();
    if (failed()) return -1;
    if (tok_.kind == Tok::Implies) {
      std::size_t pos = tok_.pos;
      advance();
      int r = parseImplies();
      if (failed()) return -1;
      return binary(SyntaxOp::Implies, pos, l, r);
    }
    return l;
  }

  int parseOr() {
    int l = parseAnd();
    while (!failed() && tok_.kind == Tok::Or) {
      std::size_t pos = tok_.pos;
      advance();
      int r = parseAnd();
      if (failed()) return -1;
      l = binary(SyntaxOp::Or, pos, l, r);
    }
    return l;
  }

  int parseAnd() {
    int l = parseUntil();
    while (!failed() && tok_.kind == Tok::And) {
      std::size_t pos = tok_.pos;
      advance();
      int r = parseUntil();
      if (failed()) return -1;
      l = binary(SyntaxOp::And, pos, l, r);
    }
    return l;
  }

  int parseUntil() {
    DepthGuard g(*this);
    if (failed()) return -1;
    int l = parseUnary();
    if (failed()) return -1;
    SyntaxOp op;
    if (isWord("U"))
      op = SyntaxOp::Until;
    else if (isWord("R"))
      op = SyntaxOp::Release;
    else if (isWord("W"))
      op = SyntaxOp::WeakUntil;
    else
      return l;
    std::size_t pos = tok_.pos;
    advance();
    int r = parseUntil();
    if (failed()) return -1;
    return binary(op, pos, l, r);
  }

  int parseUnary() {
    DepthGuard g(*this);
    if (failed()) return -1;
    SyntaxOp op;
    bool prefix = true;
    if (tok_.kind == Tok::Not)
      op = SyntaxOp::Not;
    else if (tok_.kind == Tok::Diamond || isWord("F"))
      op = SyntaxOp::Finally;
    else if (tok_.kind == Tok::Box || isWord("G"))
      op = SyntaxOp::Globally;
    else if (isWord("X"))
      op = SyntaxOp::Next;
    else
      prefix = false;
    if (!prefix) return parsePrimary();
    std::size_t pos = tok_.pos;
    advance();
    int operand = parseUnary();
    if (failed()) return -1;
    return binary(op, pos, operand, -1);
  }

  // Reads a region or object name inside an atom: [A-Za-z0-9_.-]+, then checks it.
  bool parseName(std::string& out, std::size_t& outPos, std::string_view what) {
    skipSpace();
    std::size_t j = i_;
    while (j < text_.size() && isNameChar(text_[j])) ++j;
    if (j == i_) {
      advance();
      fail(tok_.pos, "expected " + std::string(what) + " name, found " + describe(tok_));
      return false;
    }
    out = std::string(text_.substr(i_, j - i_));
    outPos = i_;
    if (!isIdentifier(out)) {
      fail(i_, "'" + out + "' is not a valid " + std::string(what) + " name");
      return false;
    }
    i_ = j;
    advance();
    return true;
  }

  bool expect(Tok kind, std::string_view what) {
    if (tok_.kind != kind) {
      fail(tok_.pos, "expected " + std::string(what) + ", found " + describe(tok_));
      return false;
    }
    return true;
  }

  int parseAtom(SyntaxOp op) {
    SyntaxNode n;
    n.op = op;
    n.pos = tok_.pos;
    advance();
    if (!expect(Tok::LParen, "'(' after '" + std::string(opName(op)) + "'")) return -1;
    // Do not advance(): names may contain '.' and '-', so they are read character by character.
    const bool region = op == SyntaxOp::At;
    if (!parseName(n.name1, n.name1Pos, region ? "region" : "object")) return -1;
    if (op == SyntaxOp::In) {
      if (!expect(Tok::Comma, "',' between the object and the region of 'in'")) return -1;
      if (!parseName(n.name2, n.name2Pos, "region")) return -1;
    }
    if (!expect(Tok::RParen, "')' to close '" + std::string(opName(op)) + "('")) return -1;
    advance();
    return add(std::move(n));
  }

  int parsePrimary() {
    if (tok_.kind == Tok::LParen) {
      advance();
      int inner = parseImplies();
      if (failed()) return -1;
      if (!expect(Tok::RParen, "')'")) return -1;
      advance();
      return inner;
    }
    if (tok_.kind == Tok::Word) {
      if (tok_.text == "true" || tok_.text == "false") {
        SyntaxNode n;
        n.op = tok_.text == "true" ? SyntaxOp::True : SyntaxOp::False;
        n.pos = tok_.pos;
        advance();
        return add(std::move(n));
      }
      if (tok_.text == "at") return parseAtom(SyntaxOp::At);
      if (tok_.text == "in") return parseAtom(SyntaxOp::In);
      if (tok_.text == "carry") return parseAtom(SyntaxOp::Carry);
      if (tok_.text == "U" || tok_.text == "R" || tok_.text == "W") {
        fail(tok_.pos, "'" + std::string(tok_.text) + "' needs a left operand");
        return -1;
      }
      fail(tok_.pos, "unknown word '" + std::string(tok_.text) +
                         "' (expected at(R), in(O, R), carry(O), true, false, !, F or '(')");
      return -1;
    }
    if (tok_.kind == Tok::End) {
      fail(tok_.pos,
           tree_.nodes.empty() && tok_.pos == 0 ? "empty formula" : "unexpected end of formula");
      return -1;
    }
    fail(tok_.pos, "unexpected " + describe(tok_));
    return -1;
  }

  std::string_view text_;
  std::size_t i_ = 0;
  Token tok_;
  int depth_ = 0;
  SyntaxTree tree_;
};

}  // namespace

SyntaxTree parseLtl(std::string_view text) {
  return Parser(text).run();
}

std::string_view opName(SyntaxOp op) {
  switch (op) {
    case SyntaxOp::True:
      return "true";
    case SyntaxOp::False:
      return "false";
    case SyntaxOp::At:
      return "at";
    case SyntaxOp::In:
      return "in";
    case SyntaxOp::Carry:
      return "carry";
    case SyntaxOp::Not:
      return "!";
    case SyntaxOp::And:
      return "&";
    case SyntaxOp::Or:
      return "|";
    case SyntaxOp::Implies:
      return "->";
    case SyntaxOp::Until:
      return "U";
    case SyntaxOp::Finally:
      return "F";
    case SyntaxOp::Globally:
      return "G";
    case SyntaxOp::Next:
      return "X";
    case SyntaxOp::Release:
      return "R";
    case SyntaxOp::WeakUntil:
      return "W";
  }
  return "?";
}

bool isIdentifier(std::string_view s) {
  if (s.empty() || !isWordStart(s[0])) return false;
  for (char c : s) {
    if (!isNameChar(c)) return false;
  }
  return true;
}

}  // namespace lockstep::core::ltl
