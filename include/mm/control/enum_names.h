// The names of an enum's values, written once as a table of {value, "name"}: ToString, the
// parse that inverts it and the list of valid names shown in errors all read the same table,
// so a value cannot be named in one place and forgotten in another. The names are what
// scenario files and CSV columns hold; they never change once shipped.
//
//   inline constexpr auto kShapeNames = MakeEnumNames<Shape>(
//       "shape", {{Shape::kCircle, "circle"}, {Shape::kBox, "box"}});
//   kShapeNames.ToString(Shape::kBox);  // "box"
//   kShapeNames.Parse("disc");          // throws "unknown shape 'disc'; valid: [circle, box]"
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mm::control {

template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

template <typename E, std::size_t N>
class EnumNames {
 public:
  constexpr EnumNames(std::string_view what, const std::array<EnumName<E>, N>& entries)
      : what_(what), entries_(entries) {}

  /// The value's name; "?" for a value outside the table (a cast from a bad integer).
  constexpr std::string_view ToString(E value) const {
    for (const EnumName<E>& e : entries_) {
      if (e.value == value) return e.name;
    }
    return "?";
  }

  /// The value named `name` (exact, case-sensitive). Throws std::invalid_argument:
  /// "unknown <what> '<name>'; valid: [a, b, ...]".
  E Parse(std::string_view name) const {
    for (const EnumName<E>& e : entries_) {
      if (e.name == name) return e.value;
    }
    throw std::invalid_argument("unknown " + std::string(what_) + " '" + std::string(name) +
                                "'; valid: " + List());
  }

  /// Whether `value` is one of the table's (false for a cast from a bad integer).
  constexpr bool Contains(E value) const {
    for (const EnumName<E>& e : entries_) {
      if (e.value == value) return true;
    }
    return false;
  }

  /// "[a, b, ...]" in table order.
  std::string List() const {
    std::string out = "[";
    for (std::size_t i = 0; i < N; ++i) out += (i ? ", " : "") + std::string(entries_[i].name);
    return out + "]";
  }

  std::string_view what() const { return what_; }
  static constexpr std::size_t size() { return N; }
  constexpr auto begin() const { return entries_.begin(); }
  constexpr auto end() const { return entries_.end(); }

 private:
  std::string_view what_;
  std::array<EnumName<E>, N> entries_;
};

/// The table of E's names; N is deduced from the braced list.
template <typename E, std::size_t N>
constexpr EnumNames<E, N> MakeEnumNames(std::string_view what, const EnumName<E> (&entries)[N]) {
  std::array<EnumName<E>, N> table{};
  for (std::size_t i = 0; i < N; ++i) table[i] = entries[i];
  return EnumNames<E, N>(what, table);
}

}  // namespace mm::control
