// Private to the io module: a tokenizer over an in-memory text, shared by the
// MEDIT and the ASCII VTK readers.
//
// The hot path (skip whitespace, parse one number) works on raw pointers and
// never allocates; everything that builds a message (line numbers, quoting,
// section context) is out of line and runs only when an error is thrown.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace hexcmap::io::detail {

/// ASCII case-insensitive equality (file keywords; no locale involved).
inline bool iequals(std::string_view a, std::string_view b) noexcept {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

/// Whether a token starts like a number (for "expected a keyword" messages).
inline bool looks_numeric(std::string_view tok) noexcept {
  if (tok.empty()) return false;
  const char c = tok.front();
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

class Text_scanner {
 public:
  /// \param hash_comments  '#' at the start of a token begins a comment that
  ///        runs to the end of the line (MEDIT); VTK has no comments.
  Text_scanner(std::string_view text, const std::string& name, bool hash_comments);

  // ---- position -----------------------------------------------------------
  std::size_t offset() const noexcept { return static_cast<std::size_t>(pos_ - begin_); }
  std::size_t remaining() const noexcept { return static_cast<std::size_t>(end_ - pos_); }
  const char* position() const noexcept { return pos_; }
  /// \pre off <= text.size()
  void seek(std::size_t off) noexcept { pos_ = begin_ + off; }
  const std::string& name() const noexcept { return name_; }

  /// Skips whitespace and comments; false when the text is exhausted.
  bool skip_space() noexcept {
    for (;;) {
      while (pos_ != end_ && class_of(*pos_) == space) ++pos_;
      if (pos_ == end_) return false;
      if (class_of(*pos_) != comment) return true;
      skip_line();
    }
  }
  /// The next whitespace-delimited token, or empty at the end of the text.
  std::string_view token() noexcept {
    if (!skip_space()) return {};
    const char* start = pos_;
    while (pos_ != end_ && class_of(*pos_) != space) ++pos_;
    return {start, static_cast<std::size_t>(pos_ - start)};
  }
  /// Skips up to n tokens; returns how many were there.
  std::uint64_t skip_tokens(std::uint64_t n) noexcept;
  /// Moves past the next '\n' (or to the end).
  void skip_line() noexcept;

  // ---- numbers (each skips leading whitespace; `what` names the item) ---------
  /// A decimal integer >= 0 ("+" allowed).  Throws on end of text, on a
  /// non-integer token, on a negative value and on values >= 2^64.
  std::uint64_t read_unsigned(const char* what) {
    if (!skip_space()) fail_eof(what);
    const char* p = pos_;
    if (*p == '+') ++p;
    const char* digits = p;
    std::uint64_t v = 0;
    while (p != end_ && static_cast<unsigned char>(*p - '0') < 10) {
      if (__builtin_mul_overflow(v, 10u, &v) ||
          __builtin_add_overflow(v, static_cast<unsigned>(*p - '0'), &v))
        fail_number(what);
      ++p;
    }
    if (p == digits || (p != end_ && class_of(*p) != space)) fail_number(what);
    pos_ = p;
    return v;
  }
  /// A decimal integer that fits in int64 (used for references we ignore).
  std::int64_t read_signed(const char* what);
  /// A floating-point number as std::from_chars reads it (also "inf" and
  /// "nan": callers check finiteness, so the message can name the vertex).
  double read_double(const char* what) {
    if (!skip_space()) fail_eof(what);
    const char* p = pos_;
    if (*p == '+' && p + 1 != end_ && p[1] != '-') ++p;  // from_chars rejects '+'
    double v;
    auto [q, ec] = std::from_chars(p, end_, v);
    if (ec != std::errc{} || (q != end_ && class_of(*q) != space)) return read_double_slow(what);
    pos_ = q;
    return v;
  }

  // ---- section context, used only to build messages -------------------------
  /// Names the section being read and how many entries it declares; messages
  /// then say "Vertices entry 5 of 10" and, at the end of the text, "after 4
  /// of 10 entries".  count 0 = header context ("Vertices: ...").
  void begin_section(std::string_view section, std::uint64_t count) noexcept {
    section_ = section;
    count_ = count;
    entry_ = 0;
  }
  /// \pre i < count given to begin_section (0-based entry being read).
  void set_entry(std::uint64_t i) noexcept { entry_ = i; }
  void end_section() noexcept { begin_section({}, 0); }

  /// Throws unless `count` entries of at least `min_bytes` bytes each (tokens
  /// plus separators) fit in the text left; called before reserving memory.
  void check_count_fits(std::uint64_t count, std::size_t min_bytes) const;

  /// The most tokens the sections may declare in all (Read_limits::max_tokens).
  void set_token_limit(std::uint64_t limit) noexcept { token_limit_ = limit; }
  /// Adds a section's declared tokens (`count` entries of `per_entry`) to the
  /// running total; throws, naming the section, once it passes the limit.
  void declare_tokens(std::uint64_t count, std::uint64_t per_entry);

  // ---- errors (cold) -----------------------------------------------------------
  std::size_t line_at(std::size_t off) const noexcept;
  [[noreturn]] void fail_at(std::size_t off, const std::string& message) const;
  [[noreturn]] void fail(const std::string& message) const { fail_at(offset(), message); }
  /// "end of file in SECTION after K of N entries (expected WHAT)".
  [[noreturn]] void fail_eof(const char* what) const;
  /// "SECTION entry K of N: expected WHAT, found 'TOKEN'" for the token at the
  /// current position (or the sign / overflow variants of it).
  [[noreturn]] void fail_number(const char* what, bool negative_allowed = false) const;
  /// "unknown keyword 'KW'", or, for a number where a keyword belongs,
  /// "expected a keyword, found 'KW'" with a hint at a too small count.
  [[noreturn]] void fail_keyword(std::string_view kw, std::size_t off) const;
  /// "SECTION entry K of N: " or "SECTION: " or "".
  std::string context() const;
  /// The token that ends at the current position (the one just read).
  std::string_view last_token() const noexcept;
  /// Quotes a token for a message: at most 40 characters, non-printables escaped.
  static std::string quote(std::string_view token);

 private:
  enum Char_class : unsigned char { other = 0, space = 1, comment = 2 };
  Char_class class_of(char c) const noexcept {
    return static_cast<Char_class>(classes_[static_cast<unsigned char>(c)]);
  }
  double read_double_slow(const char* what);
  std::string_view token_at_pos() const noexcept;

  const char* begin_;
  const char* pos_;
  const char* end_;
  const unsigned char* classes_;
  const std::string& name_;
  std::string_view section_;
  std::uint64_t count_ = 0;
  std::uint64_t entry_ = 0;
  std::uint64_t token_limit_ = UINT64_MAX;
  std::uint64_t tokens_declared_ = 0;
};

}  // namespace hexcmap::io::detail
