#include "text_scanner.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "hexcmap/io/input_error.h"

namespace hexcmap::io::detail {
namespace {

// The C locale's isspace set; other control bytes are token characters, so
// garbage shows up quoted in "expected a number" rather than vanishing.
constexpr std::array<unsigned char, 256> make_classes(bool hash_comments) {
  std::array<unsigned char, 256> t{};
  for (unsigned char c : {' ', '\t', '\n', '\v', '\f', '\r'}) t[c] = 1;
  if (hash_comments) t['#'] = 2;
  return t;
}
constexpr auto plain_classes = make_classes(false);
constexpr auto comment_classes = make_classes(true);

}  // namespace

Text_scanner::Text_scanner(std::string_view text, const std::string& name, bool hash_comments)
    : begin_(text.data()),
      pos_(text.data()),
      end_(text.data() + text.size()),
      classes_(hash_comments ? comment_classes.data() : plain_classes.data()),
      name_(name) {}

std::uint64_t Text_scanner::skip_tokens(std::uint64_t n) noexcept {
  for (std::uint64_t i = 0; i < n; ++i) {
    if (!skip_space()) return i;
    while (pos_ != end_ && class_of(*pos_) != space) ++pos_;
  }
  return n;
}

void Text_scanner::skip_line() noexcept {
  const void* nl = std::memchr(pos_, '\n', remaining());
  pos_ = nl ? static_cast<const char*>(nl) + 1 : end_;
}

std::int64_t Text_scanner::read_signed(const char* what) {
  if (!skip_space()) fail_eof(what);
  const char* p = pos_;
  const bool negative = *p == '-';
  if (negative || *p == '+') ++p;
  const char* digits = p;
  std::uint64_t v = 0;
  while (p != end_ && static_cast<unsigned char>(*p - '0') < 10) {
    if (__builtin_mul_overflow(v, 10u, &v) ||
        __builtin_add_overflow(v, static_cast<unsigned>(*p - '0'), &v))
      fail_number(what, true);
    ++p;
  }
  if (p == digits || (p != end_ && class_of(*p) != space)) fail_number(what, true);
  if (v > static_cast<std::uint64_t>(INT64_MAX) + (negative ? 1 : 0)) fail_number(what, true);
  pos_ = p;
  return negative ? static_cast<std::int64_t>(0 - v) : static_cast<std::int64_t>(v);
}

double Text_scanner::read_double_slow(const char* what) {
  // from_chars said "out of range" (|x| > DBL_MAX or below the denormals) or
  // rejected the token.  strtod gives the IEEE answer for the former (inf, or
  // a denormal / 0), which keeps such files readable or reports them as
  // non-finite with the vertex named.
  const std::string_view tok = token_at_pos();
  const char* p = tok.data();
  if (*p == '+' && tok.size() > 1 && p[1] != '-') ++p;
  double v;
  auto [q, ec] = std::from_chars(p, tok.data() + tok.size(), v);
  if (ec == std::errc::result_out_of_range && q == tok.data() + tok.size() && tok.size() < 4096) {
    const std::string copy(tok);
    errno = 0;
    char* stop = nullptr;
    v = std::strtod(copy.c_str(), &stop);
    if (stop == copy.c_str() + copy.size()) {
      pos_ = tok.data() + tok.size();
      return v;
    }
  }
  fail_number(what);
}

void Text_scanner::check_count_fits(std::uint64_t count, std::size_t min_bytes) const {
  // count entries of min_bytes each need count*min_bytes - 1 bytes (the last
  // separator may be missing).
  const std::uint64_t capacity = (static_cast<std::uint64_t>(remaining()) + 1) / min_bytes;
  if (count <= capacity) return;
  fail(std::string(section_) + ": count " + std::to_string(count) + " cannot fit in the " +
       std::to_string(remaining()) + " bytes left (each entry needs at least " +
       std::to_string(min_bytes) + "); truncated file or wrong count");
}

void Text_scanner::declare_tokens(std::uint64_t count, std::uint64_t per_entry) {
  std::uint64_t tokens = 0;
  if (__builtin_mul_overflow(count, per_entry, &tokens) ||
      __builtin_add_overflow(tokens_declared_, tokens, &tokens_declared_) || tokens_declared_ > token_limit_)
    fail(std::string(section_) + (section_.empty() ? "" : ": ") + "the file declares more than " +
         std::to_string(token_limit_) + " numbers in all (" + std::to_string(count) +
         " entries here), the reader's limit (Read_limits::max_tokens, --max-input-tokens)");
}

std::size_t Text_scanner::line_at(std::size_t off) const noexcept {
  return 1 + static_cast<std::size_t>(std::count(begin_, begin_ + off, '\n'));
}

void Text_scanner::fail_at(std::size_t off, const std::string& message) const {
  throw Input_error(name_, line_at(off), message);
}

void Text_scanner::fail_keyword(std::string_view kw, std::size_t off) const {
  if (looks_numeric(kw))
    fail_at(off, "expected a keyword, found " + quote(kw) +
                     " (does the section before hold more entries than its count says?)");
  fail_at(off, "unknown keyword " + quote(kw));
}

std::string Text_scanner::context() const {
  if (section_.empty()) return {};
  if (count_ == 0) return std::string(section_) + ": ";
  return std::string(section_) + " entry " + std::to_string(entry_ + 1) + " of " +
         std::to_string(count_) + ": ";
}

void Text_scanner::fail_eof(const char* what) const {
  std::string m = "unexpected end of file";
  if (!section_.empty()) {
    m += " in " + std::string(section_);
    if (count_ != 0)
      m += " after " + std::to_string(entry_) + " of " + std::to_string(count_) + " entries";
  }
  m += std::string(" (expected ") + what + ")";
  // The line of the last byte: where the reader ran out.
  fail_at(end_ == begin_ ? 0 : static_cast<std::size_t>(end_ - begin_) - 1, m);
}

std::string_view Text_scanner::token_at_pos() const noexcept {
  const char* e = pos_;
  while (e != end_ && class_of(*e) != space) ++e;
  return {pos_, static_cast<std::size_t>(e - pos_)};
}

std::string_view Text_scanner::last_token() const noexcept {
  const char* b = pos_;
  while (b != begin_ && class_of(b[-1]) != space) --b;
  return {b, static_cast<std::size_t>(pos_ - b)};
}

void Text_scanner::fail_number(const char* what, bool negative_allowed) const {
  const std::string_view tok = token_at_pos();
  std::string_view digits = tok;
  const bool negative = !digits.empty() && digits.front() == '-';
  if (negative || (!digits.empty() && digits.front() == '+')) digits.remove_prefix(1);
  const bool integer = !digits.empty() && std::all_of(digits.begin(), digits.end(), [](char c) {
    return c >= '0' && c <= '9';
  });
  // "a vertex count" reads right after "expected"; without the article after it.
  std::string_view noun = what;
  for (std::string_view article : {"a ", "an "})
    if (noun.substr(0, article.size()) == article) noun.remove_prefix(article.size());
  std::string m = context();
  if (integer && negative && !negative_allowed)
    m += std::string(noun) + " is negative: " + quote(tok);
  else if (integer)
    m += std::string(noun) + " is out of range: " + quote(tok);
  else
    m += std::string("expected ") + what + ", found " + quote(tok);
  fail(m);
}

std::string Text_scanner::quote(std::string_view token) {
  constexpr std::size_t max_shown = 40;
  std::string q = "'";
  for (std::size_t i = 0; i < token.size() && i < max_shown; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      q += static_cast<char>(c);
    } else {
      static constexpr char hex[] = "0123456789abcdef";
      q += "\\x";
      q += hex[c >> 4];
      q += hex[c & 15];
    }
  }
  if (token.size() > max_shown) q += "...";
  q += "'";
  return q;
}

}  // namespace hexcmap::io::detail
