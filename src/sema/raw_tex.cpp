#include "sema/raw_tex.h"

#include <algorithm>

#include "sema/tex_allowlist.h"

namespace dc::sema {

namespace {

constexpr std::string_view kWhy =
    "notation strings and emit titles are pasted into the generated LaTeX, so they may use only "
    "letters, digits, "
    "operators, spaces, braces, ^ _ ' and the math commands listed in docs/latex.md (\"Raw TeX\")";
constexpr std::string_view kTrustedHint =
    "for TeX from a trusted source, --unsafe-tex lifts this restriction";

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_control(char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }
bool is_ascii(char c) { return static_cast<unsigned char>(c) < 0x80; }

/// Characters that are ordinary math: they print as themselves in every context.
bool is_math_char(char c) {
  return is_letter(c) || is_digit(c) ||
         std::string_view("+-*/=<>()[]|,.;:!?").find(c) != std::string_view::npos;
}

/// What \text{...} may hold: characters that print as themselves in text (no '<', '>', '|',
/// which OT1 fonts print as other glyphs, and nothing TeX treats specially).
bool is_text_char(char c) {
  return is_letter(c) || is_digit(c) ||
         std::string_view(" .,;:!?()[]/-+=*'").find(c) != std::string_view::npos;
}

std::size_t utf8_length(std::string_view s, std::size_t i) {
  std::size_t n = 1;
  while (i + n < s.size() && (static_cast<unsigned char>(s[i + n]) & 0xC0) == 0x80) ++n;
  return n;
}

/// A byte that pdflatex cannot read as it is, whatever the trust (also after a backslash).
std::optional<RawTexProblem> unreadable_byte(std::string_view s, std::size_t i) {
  const char c = s[i];
  if (!is_ascii(c))
    return RawTexProblem{
        i,
        utf8_length(s, i),
        "non-ASCII character in TeX",
        {"write it as a TeX command (\\alpha for the Greek letter, \\prime or ' for a prime), so "
         "the document compiles with pdflatex"}};
  if (is_control(c)) return RawTexProblem{i, 1, "control character in TeX", {}};
  return std::nullopt;
}

/// Problems that break the generated document whatever the trust: the same in both modes.
std::optional<RawTexProblem> character_problem(std::string_view s, std::size_t i) {
  if (auto p = unreadable_byte(s, i)) return p;
  if (s[i] == '%') return RawTexProblem{i, 1, "'%' would comment out the rest of the line", {}};
  return std::nullopt;
}

/// The message for a character that is not allowed in untrusted TeX.
RawTexProblem refused_character(std::string_view s, std::size_t i) {
  if (auto p = character_problem(s, i)) return *p;
  const char c = s[i];
  const std::string quoted = std::string("'") + c + "'";
  switch (c) {
    case '#':
      return {i, 1, "'#' (TeX's macro parameter character) is not allowed", {std::string(kWhy)}};
    case '$': return {i, 1, "'$' is not allowed: the string is already set in math mode", {}};
    case '&': return {i, 1, "'&' would break the alignment of the derivation", {}};
    case '~':
      return {
          i, 1, "'~' (an active character) is not allowed", {"write '\\ ' or '\\,' for a space"}};
    default: return {i, 1, quoted + " is not allowed in raw TeX", {std::string(kWhy)}};
  }
}

struct Refusal {
  RawTexProblem problem;
};

/// A recursive-descent parser of the allowed math. It follows TeX's own rules for what an
/// argument is, so that what it accepts is what pdflatex typesets: an argument is one
/// character, one command or a group in braces; a base has at most one superscript (primes
/// count as one, merged with a '^' right after them) and one subscript; \left pairs with \right
/// inside its group; the optional argument of \sqrt ends at the first ']' outside braces.
class AllowlistParser {
 public:
  explicit AllowlistParser(std::string_view tex) : s_(tex) {}

  void parse() { list(Stop::end, false, 0); }

 private:
  enum class Stop { end, brace, bracket, right };

  // The scripts already attached to the current base.
  struct Base {
    bool sup = false, sub = false;
  };

  struct Control {
    std::size_t at = 0, length = 0;  // the backslash and the name
    std::string_view name;
    std::string tex() const { return "\\" + std::string(name); }
    std::string text() const { return "'" + tex() + "'"; }
  };

  // Deeper nesting is refused: the parser recurses once per level, and a notation of a million
  // braces must be an error, not a stack overflow. No slide needs more.
  static constexpr int kMaxDepth = 100;

  std::string_view s_;
  std::size_t i_ = 0;
  int depth_ = 0;

  [[noreturn]] static void refuse(std::size_t at, std::size_t length, std::string message,
                                  std::vector<std::string> notes = {}) {
    throw Refusal{{at, length, std::move(message), std::move(notes)}};
  }
  [[noreturn]] void refuse_character(std::size_t at) const {
    throw Refusal{refused_character(s_, at)};
  }

  bool at_end() const { return i_ >= s_.size(); }
  char peek() const { return s_[i_]; }
  void skip_spaces() {
    while (!at_end() && peek() == ' ') ++i_;
  }

  // A math list up to `stop`. `in_optional`: inside \sqrt[...] (outside braces), where the
  // first ']' ends the argument whatever else is open.
  void list(Stop stop, bool in_optional, std::size_t opened_at) {
    const bool nested = stop != Stop::end;
    if (nested && ++depth_ > kMaxDepth)
      refuse(opened_at, 1, "nested more than " + std::to_string(kMaxDepth) + " levels deep");
    struct Leave {
      int& depth;
      bool nested;
      ~Leave() { depth -= nested; }
    } leave{depth_, nested};
    Base base;
    // At the top level a script needs a base of the string's own: the string is printed after
    // other math, and x_2 followed by "_1" would be a double subscript.
    bool has_base = stop != Stop::end;
    for (;;) {
      skip_spaces();
      if (at_end()) {
        if (stop == Stop::end) return;
        refuse_unclosed(stop, opened_at);
      }
      if (closes(stop, in_optional)) return;
      const char c = peek();
      if ((c == '^' || c == '_' || c == '\'') && !has_base) refuse_script_without_base(c);
      if (c == '^' || c == '_') {
        script(base);
        continue;
      }
      if (c == '\'') {
        primes(base);
        continue;
      }
      has_base = true;
      if (c == '{') {
        const std::size_t at = i_++;
        list(Stop::brace, false, at);
        base = {};
        continue;
      }
      if (c == '\\') {
        const Control cmd = control();
        if (cmd.name == "right") {
          if (stop != Stop::right)
            refuse(cmd.at, cmd.length, "'\\right' without a '\\left' before it in its group");
          delimiter(cmd, in_optional);
          return;
        }
        command(cmd, in_optional);
        base = {};
        continue;
      }
      if (!is_math_char(c)) refuse_character(i_);
      ++i_;
      base = {};
    }
  }

  // Whether the character at i_ closes the list that `stop` names (and is consumed); a closer
  // that belongs to no open group is refused.
  bool closes(Stop stop, bool in_optional) {
    const char c = peek();
    if (c == '}') {
      if (stop == Stop::brace) return ++i_, true;
      if (stop == Stop::right)
        refuse(i_, 1, "'}' closes the group before the '\\right' of a '\\left'",
               {"a \\left and its \\right must be in the same group"});
      refuse(i_, 1, "unbalanced '}'");
    }
    if (c == ']' && (stop == Stop::bracket || in_optional)) {
      if (stop == Stop::bracket) return ++i_, true;
      refuse(i_, 1, "this ']' would end the optional argument of \\sqrt here",
             {"put it in braces: {]}"});
    }
    return false;
  }

  // A script or prime at the start of the notation would attach to the math printed before it.
  [[noreturn]] void refuse_script_without_base(char c) const {
    refuse(i_, 1,
           std::string(c == '\''  ? "a prime"
                       : c == '^' ? "a superscript"
                                  : "a subscript") +
               " at the start has no base: it would attach to the math before the notation",
           {"write {}" + std::string(1, c) + "... for one on nothing"});
  }

  // The string ended inside a group, an optional argument or a \left.
  [[noreturn]] static void refuse_unclosed(Stop stop, std::size_t opened_at) {
    if (stop == Stop::bracket)
      refuse(opened_at, 1, "the '[' of \\sqrt's optional argument is never closed with ']'");
    if (stop == Stop::right) refuse(opened_at, 5, "'\\left' without a matching '\\right'");
    refuse(opened_at, 1, "unbalanced '{': it is never closed");
  }

  // The bytes of the control sequence whose backslash is at `at`: \name or \x.
  std::size_t control_length(std::size_t at) const {
    std::size_t j = at + 1;
    while (j < s_.size() && is_letter(s_[j])) ++j;
    return j == at + 1 ? std::min<std::size_t>(2, s_.size() - at) : j - at;
  }

  // A control sequence at the backslash at i_: its name, i_ past it.
  Control control() {
    Control c;
    c.at = i_++;
    if (at_end()) refuse(c.at, 1, "the TeX ends with a lone backslash");
    if (is_letter(peek())) {
      std::size_t j = i_;
      while (j < s_.size() && is_letter(s_[j])) ++j;
      c.name = s_.substr(i_, j - i_);
      i_ = j;
    } else {
      if (auto p = unreadable_byte(s_, i_)) throw Refusal{*p};
      c.name = s_.substr(i_++, 1);
    }
    c.length = i_ - c.at;
    return c;
  }

  const TexCommand& allowed(const Control& c) const {
    if (const TexCommand* cmd = find_tex_command(c.name)) return *cmd;
    if (c.name == "\\") refuse(c.at, c.length, "'\\\\' (a line break) is not allowed in raw TeX");
    refuse(c.at, c.length, c.text() + " is not one of the TeX commands allowed here",
           {std::string(kWhy), std::string(kTrustedHint)});
  }

  void command(const Control& c, bool in_optional) {
    const TexCommand& cmd = allowed(c);
    switch (cmd.args) {
      case TexArgs::math_char:
      case TexArgs::none: return;
      case TexArgs::math: return argument(c, Unbraced::math_char);
      case TexArgs::math2:
        argument(c, Unbraced::any_symbol);
        return argument(c, Unbraced::any_symbol);
      case TexArgs::root:
        skip_spaces();
        if (!at_end() && peek() == '[') {
          if (in_optional)
            refuse(i_, 1, "a \\sqrt with an index inside another \\sqrt's index",
                   {"put the inner one in braces"});
          const std::size_t at = i_++;
          list(Stop::bracket, true, at);
        }
        return argument(c, Unbraced::math_char);
      case TexArgs::text: return text_argument(c);
      case TexArgs::left: delimiter(c, in_optional); return list(Stop::right, in_optional, c.at);
      case TexArgs::delimiter: return delimiter(c, in_optional);
      case TexArgs::right: break;  // handled by list()
    }
  }

  // The argument of a command: a group, one character or one command without arguments.
  // What an argument without braces may be besides one character: \frac and the other
  // two-argument commands are macros, which take any one token; \sqrt, the accents and
  // \overline end in TeX primitives (\radical, \mathaccent) that read a math field, like ^ does.
  enum class Unbraced { math_char, any_symbol };

  void argument(const Control& of, Unbraced unbraced) {
    skip_spaces();
    if (at_end())
      refuse(of.at, of.length, of.text() + " needs an argument here",
             {"write it in braces after it"});
    const auto accepts = [&](const TexCommand& cmd) {
      return cmd.args == TexArgs::math_char ||
             (unbraced == Unbraced::any_symbol && cmd.args == TexArgs::none);
    };
    const auto refuse_unbraced = [&](const Control& a) {
      refuse(a.at, a.length, "the argument " + a.text() + " of " + of.text() + " must be in braces",
             {"write " + of.tex() + "{" + a.tex() + "...}"});
    };
    argument_after(of.text(), accepts, refuse_unbraced);
  }

  // What follows a command or script that takes an argument: a group, one character, or one
  // command that `accepts` takes without braces (else `refuse_unbraced` says to brace it).
  // `taker` names the command or script in messages.
  template <class Accepts, class RefuseUnbraced>
  void argument_after(const std::string& taker, Accepts accepts, RefuseUnbraced refuse_unbraced) {
    const char c = peek();
    if (c == '{') {
      const std::size_t at = i_++;
      return list(Stop::brace, false, at);
    }
    if (c == '\\') {
      const Control a = control();
      if (!accepts(allowed(a))) refuse_unbraced(a);
      return;
    }
    if (c == '}' || c == '^' || c == '_' || c == '\'' || c == '[' || c == ']')
      refuse(i_, 1, taker + " needs an argument before this '" + std::string(1, c) + "'",
             {"write its argument in braces"});
    if (!is_math_char(c)) refuse_character(i_);
    ++i_;
  }

  // ^ or _ and its argument: one character, a math character command, or a group.
  void script(Base& base) {
    const std::size_t at = i_;
    const char c = s_[i_++];
    bool& seen = c == '^' ? base.sup : base.sub;
    if (seen)
      refuse(at, 1,
             std::string(c == '^' ? "a second superscript" : "a second subscript") +
                 " on the same base (TeX stops with \"Double " +
                 (c == '^' ? "superscript" : "subscript") + "\")",
             {c == '^' ? "group it: {x^a}^b, or x^{ab}" : "group it: {x_a}_b, or x_{ab}"});
    seen = true;
    script_argument(at, c);
  }

  void script_argument(std::size_t script_at, char script) {
    skip_spaces();
    const std::string what = std::string("'") + script + "'";
    if (at_end())
      refuse(script_at, 1, what + " needs an argument",
             {"write x" + std::string(1, script) + "{...}"});
    const auto accepts = [](const TexCommand& cmd) { return cmd.args == TexArgs::math_char; };
    const auto refuse_unbraced = [&](const Control& a) {
      refuse(a.at, a.length, a.text() + " after " + what + " must be in braces",
             {"write " + std::string(1, script) + "{" + a.tex() + "}"});
    };
    argument_after(what, accepts, refuse_unbraced);
  }

  // A run of primes: one superscript, merged with a '^' that follows at once (x'^2).
  void primes(Base& base) {
    const std::size_t at = i_;
    if (base.sup)
      refuse(at, 1,
             "a prime after a superscript is a second superscript (TeX stops with \"Double "
             "superscript\")",
             {"write x'^2, or {x^2}'"});
    while (!at_end() && peek() == '\'') ++i_;
    base.sup = true;
    if (!at_end() && peek() == '^') {
      const std::size_t caret = i_++;
      script_argument(caret, '^');
    }
  }

  // \text{...}: characters that print as themselves, nothing else.
  void text_argument(const Control& of) {
    skip_spaces();
    if (at_end() || peek() != '{')
      refuse(of.at, of.length, "\\text needs its text in braces", {"write \\text{...}"});
    const std::size_t open = i_++;
    for (; !at_end() && peek() != '}'; ++i_) {
      const char c = peek();
      if (is_text_char(c)) continue;
      if (auto p = character_problem(s_, i_)) throw Refusal{*p};
      refuse(i_, c == '\\' ? control_length(i_) : 1,
             "\\text{...} may hold only plain text: letters, digits, spaces and . , ; : ! ? ( ) [ "
             "] / - + = * '",
             {"end the text before it: \\text{if } x > 0", std::string(kTrustedHint)});
    }
    if (at_end()) refuse(open, 1, "unbalanced '{': it is never closed");
    ++i_;
  }

  // A delimiter after \left, \right or \bigl: one character or one delimiter command.
  void delimiter(const Control& of, bool in_optional) {
    skip_spaces();
    if (at_end())
      refuse(of.at, of.length, of.text() + " needs a delimiter after it",
             {"for example \\left( ... \\right)"});
    const char c = peek();
    if (c == '\\') {
      const Control d = control();
      if (!is_delimiter_command(d.name))
        refuse(d.at, d.length, d.text() + " is not a delimiter " + of.text() + " accepts",
               {"delimiters: ( ) [ ] | / . \\{ \\} \\| \\langle \\rangle \\lvert \\rvert \\lVert "
                "\\rVert \\lfloor "
                "\\rfloor \\lceil \\rceil \\vert \\Vert"});
      return;
    }
    if (c == ']' && in_optional)
      refuse(i_, 1, "this ']' would end the optional argument of \\sqrt here",
             {"put the \\left ... \\right in braces"});
    if (!is_delimiter_char(c)) {
      if (!is_math_char(c)) refuse_character(i_);
      refuse(i_, 1, "'" + std::string(1, c) + "' is not a delimiter " + of.text() + " accepts",
             {"delimiters: ( ) [ ] | / . and \\{ \\} \\langle \\rangle \\lvert \\rvert ..."});
    }
    ++i_;
  }
};

/// --unsafe-tex: any TeX, except what would break the document around it.
std::optional<RawTexProblem> check_trusted(std::string_view tex) {
  std::vector<std::size_t> open;
  for (std::size_t i = 0; i < tex.size(); ++i) {
    if (auto p = character_problem(tex, i)) return p;
    switch (tex[i]) {
      case '\\':
        if (i + 1 == tex.size())
          return RawTexProblem{i, 1, "the TeX ends with a lone backslash", {}};
        if (auto p = unreadable_byte(tex, i + 1)) return p;
        ++i;  // \{ \} \% are not braces or comments
        break;
      case '{': open.push_back(i); break;
      case '}':
        if (open.empty()) return RawTexProblem{i, 1, "unbalanced '}'", {}};
        open.pop_back();
        break;
      default: break;
    }
  }
  if (!open.empty()) return RawTexProblem{open.back(), 1, "unbalanced '{': it is never closed", {}};
  return std::nullopt;
}

}  // namespace

std::optional<RawTexProblem> check_raw_tex(std::string_view tex, TexTrust trust) {
  if (tex.find_first_not_of(' ') == std::string_view::npos)
    return RawTexProblem{0,
                         tex.empty() ? 0 : tex.size(),
                         "empty TeX string",
                         {"write the TeX for the name, e.g. \"\\mathbf{q}\""}};
  if (trust == TexTrust::trusted) return check_trusted(tex);
  // ^^ first: it can spell any character, so no other reading of the string means anything
  if (const auto at = tex.find("^^"); at != std::string_view::npos)
    return RawTexProblem{
        at,
        2,
        "'^^' spells a character by its code (^^5c is a backslash) and is not allowed",
        {std::string(kTrustedHint)}};
  try {
    AllowlistParser(tex).parse();
  } catch (const Refusal& r) {
    return r.problem;
  }
  // x' followed by spaces: a superscript printed after the notation (x' ^2) would be a second
  // one, since TeX merges a prime only with a ^ right after it
  const std::size_t last = tex.find_last_not_of(' ');
  if (tex[last] == '\'' && last + 1 < tex.size())
    return RawTexProblem{
        last + 1,
        tex.size() - last - 1,
        "a space after the final prime",
        {"remove it: a superscript printed after the notation would be a second one"}};
  return std::nullopt;
}

bool validate_raw_tex(std::string_view tex, const TexOrigin& origin, std::string_view what,
                      TexTrust trust, diag::Sink& sink) {
  const auto p = check_raw_tex(tex, trust);
  if (!p) return true;
  const diag::Span at = span_in_string(origin.source.slice(origin.token), origin.token,
                                       origin.offset_in_value + p->offset, p->length);
  sink.error(diag::Code::invalid_notation, at, "invalid " + std::string(what) + ": " + p->message,
             p->notes);
  return false;
}

diag::Span span_in_string(std::string_view token_text, diag::Span token_span, std::size_t offset,
                          std::size_t length) {
  // walk the token as lexer.cpp's string_value does, mapping value bytes to token bytes
  const std::size_t close = token_text.size() > 1 ? token_text.size() - 1 : token_text.size();
  std::size_t value_pos = 0, begin = close, end = close + 1;
  bool have_begin = false;
  for (std::size_t i = 1; i < close; ++i) {
    const std::size_t at = i;
    if (token_text[i] == '\\' && i + 2 < token_text.size() &&
        (token_text[i + 1] == '"' || token_text[i + 1] == '\\'))
      ++i;
    if (value_pos == offset) begin = at, have_begin = true, end = i + 1;
    ++value_pos;
    if (have_begin && value_pos >= offset + length) {
      end = i + 1;
      break;
    }
  }
  if (end > token_text.size()) end = token_text.size();
  if (begin >= end) begin = end ? end - 1 : 0;
  return {token_span.begin + static_cast<std::uint32_t>(begin),
          token_span.begin + static_cast<std::uint32_t>(end)};
}

}  // namespace dc::sema
