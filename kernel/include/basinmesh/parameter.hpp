#pragma once
// Stage parameters: the schema (ParamSpec, static data in a descriptor) and
// the values a configured stage receives (Params).
#include <basinmesh/export.hpp>

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace basinmesh {

enum class ParamType : std::uint8_t {
  boolean,
  integer,
  real,
  string,
  choice,
  path,
  boolean_list,
  integer_list,
  real_list,
  string_list,
};

BASINMESH_API std::string_view to_string(ParamType type);
BASINMESH_API bool is_list(ParamType type);

using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<bool>, std::vector<std::int64_t>,
                                std::vector<double>, std::vector<std::string>>;

// The value as a user would write it in YAML: 3, 0.25, cotangent, [120, 80].
BASINMESH_API std::string format_value(const ParamValue& value);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::string;
  std::optional<ParamValue> default_value;  // absent: the parameter is required
  std::string doc;
  std::string unit;                                 // "m", "deg", "" when dimensionless
  std::optional<double> min, max;                   // inclusive range for numbers (each element of a list)
  std::vector<std::string> choices;                 // for choice (and string lists of choices)
  std::size_t min_items = 0, max_items = SIZE_MAX;  // for lists

  [[nodiscard]] bool required() const { return !default_value.has_value(); }
};

// A choice parameter's values as (name, enum value) pairs, for choice_param() and Params::choice().
template <class E>
class EnumChoices {
 public:
  EnumChoices(std::initializer_list<std::pair<std::string_view, E>> items) : items_(items) {}
  [[nodiscard]] std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [name, value] : items_) out.emplace_back(name);
    return out;
  }
  [[nodiscard]] std::string_view name(E value) const {
    for (const auto& [name, v] : items_)
      if (v == value) return name;
    throw std::invalid_argument("a value without a name among the choices");
  }
  [[nodiscard]] E value(std::string_view name) const {
    for (const auto& [n, v] : items_)
      if (n == name) return v;
    throw std::invalid_argument("'" + std::string(name) + "' is not one of the choices");
  }

 private:
  std::vector<std::pair<std::string_view, E>> items_;
};

// Values of a configured stage: every parameter of its descriptor, defaults
// filled in, paths already resolved (against the workflow's folder).
class BASINMESH_API Params {
 public:
  void set(const std::string& name, ParamValue value) { values_[name] = std::move(value); }
  [[nodiscard]] bool has(const std::string& name) const { return values_.count(name) != 0; }
  [[nodiscard]] const ParamValue& value(const std::string& name) const;
  [[nodiscard]] const std::map<std::string, ParamValue>& all() const { return values_; }

  [[nodiscard]] bool boolean(const std::string& name) const;
  [[nodiscard]] std::int64_t integer(const std::string& name) const;
  [[nodiscard]] double real(const std::string& name) const;
  [[nodiscard]] const std::string& string(const std::string& name) const;  // string, choice or path
  [[nodiscard]] std::filesystem::path path(const std::string& name) const;
  [[nodiscard]] const std::vector<std::int64_t>& integers(const std::string& name) const;
  [[nodiscard]] const std::vector<double>& reals(const std::string& name) const;
  [[nodiscard]] const std::vector<std::string>& strings(const std::string& name) const;
  // A choice parameter as its enum value.
  template <class E>
  [[nodiscard]] E choice(const std::string& name, const EnumChoices<E>& choices) const {
    return choices.value(string(name));
  }

 private:
  std::map<std::string, ParamValue> values_;
};

}  // namespace basinmesh
