#include "syntax/lexer.h"

#include "diag/hints.h"

namespace dc::syntax {

std::string_view describe(Tok t) {
  switch (t) {
    case Tok::eof: return "end of file";
    case Tok::newline: return "end of line";
    case Tok::ident: return "a name";
    case Tok::number: return "a number";
    case Tok::string: return "a string";
    case Tok::lparen: return "'('";
    case Tok::rparen: return "')'";
    case Tok::lbracket: return "'['";
    case Tok::rbracket: return "']'";
    case Tok::comma: return "','";
    case Tok::colon: return "':'";
    case Tok::bar: return "'|'";
    case Tok::equals: return "'='";
    case Tok::not_equals: return "'!='";
    case Tok::greater: return "'>'";
    case Tok::greater_equal: return "'>='";
    case Tok::less: return "'<'";
    case Tok::less_equal: return "'<='";
    case Tok::plus: return "'+'";
    case Tok::minus: return "'-'";
    case Tok::star: return "'*'";
    case Tok::slash: return "'/'";
    case Tok::caret: return "'^'";
    case Tok::line_break: return "'\\\\'";
    case Tok::invalid: return "an invalid character";
  }
  return "a token";
}

namespace {

bool ident_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool ident_char(char c) { return ident_start(c) || (c >= '0' && c <= '9'); }
bool digit(char c) { return c >= '0' && c <= '9'; }

// whether the line at i starts with '=' or the word 'end'
bool next_line_ends_step(std::string_view s, std::size_t i) {
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
  if (i < s.size() && s[i] == '=') return true;
  return s.substr(i, 3) == "end" && (i + 3 == s.size() || !ident_char(s[i + 3]));
}

}  // namespace

std::vector<Token> lex(const SourceFile& file, diag::Sink& sink) {
  return lex_range(file, 0, file.text().size(), sink);
}

namespace {

// One pass over the text: each method reads one kind of token at i_ and pushes it.
class Lexer {
 public:
  Lexer(std::string_view s, std::size_t begin, diag::Sink& sink) : s_(s), i_(begin), sink_(sink) {}

  std::vector<Token> run() {
    while (i_ < s_.size()) {
      const char c = s_[i_];
      const std::size_t b = i_;
      if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        ++i_;
      } else if (c == '\n') {
        push(Tok::newline, b, ++i_);
      } else if (c == '#') {
        while (i_ < s_.size() && s_[i_] != '\n') ++i_;
      } else if (ident_start(c)) {
        while (i_ < s_.size() && ident_char(s_[i_])) ++i_;
        push(Tok::ident, b, i_);
      } else if (digit(c) || (c == '.' && i_ + 1 < s_.size() && digit(s_[i_ + 1]))) {
        number();
      } else if (c == '\\' && i_ + 1 < s_.size() && s_[i_ + 1] == '\\') {
        line_break();
      } else if (c == '"') {
        string();
      } else {
        symbol();
      }
    }
    push(Tok::eof, s_.size(), s_.size());
    return std::move(out_);
  }

 private:
  void push(Tok k, std::size_t b, std::size_t e) {
    out_.push_back({k, {std::uint32_t(b), std::uint32_t(e)}, s_.substr(b, e - b)});
  }

  // An exact decimal; "2x" or "1e5" is one invalid token with a hint, not two tokens.
  void number() {
    const std::size_t b = i_;
    while (i_ < s_.size() && digit(s_[i_])) ++i_;
    if (i_ < s_.size() && s_[i_] == '.') {
      ++i_;
      while (i_ < s_.size() && digit(s_[i_])) ++i_;
    }
    if (i_ < s_.size() && ident_start(s_[i_])) {
      while (i_ < s_.size() && ident_char(s_[i_])) ++i_;
      sink_.error(
          diag::Code::invalid_number, {std::uint32_t(b), std::uint32_t(i_)},
          "invalid number '" + std::string(s_.substr(b, i_ - b)) + "'",
          {"write a product with '*' (2*x); numbers are exact decimals or fractions (1/1000)"});
      push(Tok::invalid, b, i_);
    } else {
      push(Tok::number, b, i_);
    }
  }

  // The author's line break: typeset as a new aligned line, and the step goes on after it, on
  // the same source line or the next (the end of line after it is not one).
  void line_break() {
    const std::size_t b = i_;
    i_ += 2;
    push(Tok::line_break, b, i_);
    std::size_t j = i_;
    while (j < s_.size() && (s_[j] == ' ' || s_[j] == '\t' || s_[j] == '\r')) ++j;
    if (j < s_.size() && s_[j] == '#')
      while (j < s_.size() && s_[j] != '\n') ++j;
    // the step goes on on the next line, unless that line starts the next step or ends the
    // block: then the \\ ends a step and is reported as misplaced, not as a missing 'end'
    if (j < s_.size() && s_[j] == '\n' && !next_line_ends_step(s_, j + 1)) i_ = j + 1;
  }

  // A string on one line, with \" and \\ escapes.
  void string() {
    const std::size_t b = i_++;
    bool closed = false;
    while (i_ < s_.size() && s_[i_] != '\n') {
      if (s_[i_] == '\\' && i_ + 1 < s_.size() && s_[i_ + 1] != '\n') {
        i_ += 2;
        continue;
      }
      if (s_[i_] == '"') {
        closed = true;
        ++i_;
        break;
      }
      ++i_;
    }
    if (closed) return push(Tok::string, b, i_);
    sink_.error(diag::Code::unterminated_string, {std::uint32_t(b), std::uint32_t(i_)},
                "unterminated string", {"strings end with '\"' on the same line"});
    push(Tok::invalid, b, i_);
  }

  // Punctuation and operators; anything else is a run of invalid characters.
  void symbol() {
    const std::size_t b = i_;
    const bool eq_next = i_ + 1 < s_.size() && s_[i_ + 1] == '=';
    Tok k = Tok::invalid;
    std::size_t len = 1;
    switch (s_[i_]) {
      case '(': k = Tok::lparen; break;
      case ')': k = Tok::rparen; break;
      case '[': k = Tok::lbracket; break;
      case ']': k = Tok::rbracket; break;
      case ',': k = Tok::comma; break;
      case ':': k = Tok::colon; break;
      case '|': k = Tok::bar; break;
      case '=': k = Tok::equals; break;
      case '+': k = Tok::plus; break;
      case '-': k = Tok::minus; break;
      case '*': k = Tok::star; break;
      case '/': k = Tok::slash; break;
      case '^': k = Tok::caret; break;
      case '!':
        if (eq_next) k = Tok::not_equals, len = 2;
        break;
      case '>': k = eq_next ? Tok::greater_equal : Tok::greater, len = eq_next ? 2 : 1; break;
      case '<': k = eq_next ? Tok::less_equal : Tok::less, len = eq_next ? 2 : 1; break;
      default: break;
    }
    if (k == Tok::invalid && s_.substr(i_, 3) == "\xE2\x88\x92")
      k = Tok::minus, len = 3;  // U+2212 minus sign
    if (k == Tok::invalid) len = invalid_run();
    i_ += len;
    push(k, b, i_);
  }

  // One diagnostic for a run of invalid characters at i_ (binary junk would otherwise give one
  // per byte), with a hint for the mathematical characters people type; the run's length.
  std::size_t invalid_run() {
    std::size_t len = diag::utf8_char_length(s_, i_);
    auto is_junk = [&](std::size_t at) {
      const char d = s_[at];
      return !(d == ' ' || d == '\t' || d == '\n' || d == '\r' || d == '#' || d == '"' ||
               ident_char(d) ||
               std::string_view("()[],:|=+-*/^!<>.").find(d) != std::string_view::npos);
    };
    while (i_ + len < s_.size() && is_junk(i_ + len)) len += diag::utf8_char_length(s_, i_ + len);
    const bool one = len == diag::utf8_char_length(s_, i_);
    sink_.error(diag::Code::invalid_character, {std::uint32_t(i_), std::uint32_t(i_ + len)},
                one ? "invalid character in input" : "invalid characters in input",
                character_notes(len, one));
    return len;
  }

  std::vector<std::string> character_notes(std::size_t len, bool one) const {
    static constexpr std::pair<std::string_view, std::string_view> kMath[] = {
        {"\xC3\x97", "write cross(x, y) for the cross product"},
        {"\xC2\xB7", "write dot(x, y) for the scalar product"},
        {"\xE2\x8B\x85", "write dot(x, y) for the scalar product"},
        {"\xE1\xB5\x80", "write x^T for the transpose"},
        {"\xC2\xB2", "write x^2 for a square"},
        {"\xC2\xB3", "write x^3 for a cube"},
        {"\xE2\x80\x96", "write |x| for a norm"},
    };
    std::vector<std::string> notes;
    const std::string_view ch = s_.substr(i_, len);
    for (const auto& [u, note] : kMath)
      if (ch.substr(0, u.size()) == u) notes.push_back(std::string(note));
    if (notes.empty())
      if (std::string h = diag::character_hint(ch); !h.empty()) notes.push_back(std::move(h));
    if (notes.empty() && static_cast<unsigned char>(s_[i_]) >= 0x80 && one)
      notes.push_back(
          "the language is written in ASCII; the LaTeX output uses the notation you declare");
    return notes;
  }

  std::string_view s_;
  std::size_t i_;
  diag::Sink& sink_;
  std::vector<Token> out_;
};

}  // namespace

std::vector<Token> lex_range(const SourceFile& file, std::size_t begin, std::size_t end,
                             diag::Sink& sink) {
  // nothing after end is looked at
  return Lexer(std::string_view(file.text()).substr(0, end), begin, sink).run();
}

std::string string_value(std::string_view t) {
  std::string out;
  if (t.size() < 2) return out;
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    if (t[i] == '\\' && i + 2 < t.size() && (t[i + 1] == '"' || t[i + 1] == '\\')) ++i;
    out += t[i];
  }
  return out;
}

}  // namespace dc::syntax
