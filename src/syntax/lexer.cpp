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

std::vector<Token> lex(const SourceFile& file, diag::Sink& sink) { return lex_range(file, 0, file.text().size(), sink); }

std::vector<Token> lex_range(const SourceFile& file, std::size_t begin, std::size_t end, diag::Sink& sink) {
  const std::string_view s = std::string_view(file.text()).substr(0, end);  // nothing after end is looked at
  std::vector<Token> out;
  std::size_t i = begin;
  auto push = [&](Tok k, std::size_t b, std::size_t e) {
    out.push_back({k, {std::uint32_t(b), std::uint32_t(e)}, s.substr(b, e - b)});
  };
  while (i < s.size()) {
    const char c = s[i];
    const std::size_t b = i;
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
    } else if (c == '\n') {
      push(Tok::newline, b, ++i);
    } else if (c == '#') {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (ident_start(c)) {
      while (i < s.size() && ident_char(s[i])) ++i;
      push(Tok::ident, b, i);
    } else if (digit(c) || (c == '.' && i + 1 < s.size() && digit(s[i + 1]))) {
      while (i < s.size() && digit(s[i])) ++i;
      if (i < s.size() && s[i] == '.') {
        ++i;
        while (i < s.size() && digit(s[i])) ++i;
      }
      if (i < s.size() && ident_start(s[i])) {  // "2x" or "1e5": say so instead of two tokens
        while (i < s.size() && ident_char(s[i])) ++i;
        sink.error(diag::Code::invalid_number, {std::uint32_t(b), std::uint32_t(i)},
                   "invalid number '" + std::string(s.substr(b, i - b)) + "'",
                   {"write a product with '*' (2*x); numbers are exact decimals or fractions (1/1000)"});
        push(Tok::invalid, b, i);
      } else {
        push(Tok::number, b, i);
      }
    } else if (c == '\\' && i + 1 < s.size() && s[i + 1] == '\\') {
      // The author's line break: typeset as a new aligned line, and the step goes on after
      // it, on the same source line or the next (the end of line after it is not one).
      i += 2;
      push(Tok::line_break, b, i);
      std::size_t j = i;
      while (j < s.size() && (s[j] == ' ' || s[j] == '\t' || s[j] == '\r')) ++j;
      if (j < s.size() && s[j] == '#')
        while (j < s.size() && s[j] != '\n') ++j;
      // the step goes on on the next line, unless that line starts the next step or ends the
      // block: then the \\ ends a step and is reported as misplaced, not as a missing 'end'
      if (j < s.size() && s[j] == '\n' && !next_line_ends_step(s, j + 1)) i = j + 1;
    } else if (c == '"') {
      ++i;
      bool closed = false;
      while (i < s.size() && s[i] != '\n') {
        if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] != '\n') {
          i += 2;
          continue;
        }
        if (s[i] == '"') {
          closed = true;
          ++i;
          break;
        }
        ++i;
      }
      if (!closed) {
        sink.error(diag::Code::unterminated_string, {std::uint32_t(b), std::uint32_t(i)}, "unterminated string",
                   {"strings end with '\"' on the same line"});
        push(Tok::invalid, b, i);
      } else {
        push(Tok::string, b, i);
      }
    } else {
      Tok k = Tok::invalid;
      std::size_t len = 1;
      switch (c) {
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
          if (i + 1 < s.size() && s[i + 1] == '=') k = Tok::not_equals, len = 2;
          break;
        case '>':
          k = Tok::greater;
          if (i + 1 < s.size() && s[i + 1] == '=') k = Tok::greater_equal, len = 2;
          break;
        case '<':
          k = Tok::less;
          if (i + 1 < s.size() && s[i + 1] == '=') k = Tok::less_equal, len = 2;
          break;
        default: break;
      }
      if (k == Tok::invalid && s.substr(i, 3) == "\xE2\x88\x92") k = Tok::minus, len = 3;  // U+2212 minus sign
      if (k == Tok::invalid) {
        // one diagnostic for a run of invalid characters (binary junk would otherwise give one
        // per byte)
        len = diag::utf8_char_length(s, i);
        auto is_junk = [&](std::size_t at) {
          const char d = s[at];
          return !(d == ' ' || d == '\t' || d == '\n' || d == '\r' || d == '#' || d == '"' || ident_char(d) ||
                   std::string_view("()[],:|=+-*/^!<>.").find(d) != std::string_view::npos);
        };
        while (i + len < s.size() && is_junk(i + len)) len += diag::utf8_char_length(s, i + len);
        std::vector<std::string> notes;
        const std::string_view ch = s.substr(i, len);
        static constexpr std::pair<std::string_view, std::string_view> kMath[] = {
            {"\xC3\x97", "write cross(x, y) for the cross product"},
            {"\xC2\xB7", "write dot(x, y) for the scalar product"},
            {"\xE2\x8B\x85", "write dot(x, y) for the scalar product"},
            {"\xE1\xB5\x80", "write x^T for the transpose"},
            {"\xC2\xB2", "write x^2 for a square"},
            {"\xC2\xB3", "write x^3 for a cube"},
            {"\xE2\x80\x96", "write |x| for a norm"},
        };
        for (const auto& [u, note] : kMath)
          if (ch.substr(0, u.size()) == u) notes.push_back(std::string(note));
        if (notes.empty())
          if (std::string h = diag::character_hint(ch); !h.empty()) notes.push_back(std::move(h));
        if (notes.empty() && static_cast<unsigned char>(s[i]) >= 0x80 && len == diag::utf8_char_length(s, i))
          notes.push_back("the language is written in ASCII; the LaTeX output uses the notation you declare");
        sink.error(diag::Code::invalid_character, {std::uint32_t(b), std::uint32_t(b + len)},
                   len == diag::utf8_char_length(s, i) ? "invalid character in input" : "invalid characters in input",
                   std::move(notes));
      }
      i += len;
      push(k, b, i);
    }
  }
  push(Tok::eof, s.size(), s.size());
  return out;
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
