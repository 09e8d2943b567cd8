#pragma once
// What a stage is, as static data: id `kind.name`, summary, typed ports and
// parameters with type, default, range or choices, unit and doc. `basinmesh
// plugins`, `describe`, docs and validation need no stage instance.
#include <basinmesh/parameter.hpp>

#include <filesystem>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace basinmesh {

struct PortSpec {
  std::string name;       // snake_case, named after the data: model, grids, mesh, report
  std::string type_name;  // the data's kTypeName
  std::string doc;
  bool optional = false;  // an input that may stay unconnected
  bool list = false;      // an input that takes one or more producers (compare N variants)
};

// A file-format adapter's capabilities (readers.* and writers.*).
enum class Identification : std::uint8_t { no, unknown, yes };
// A cheap look at a file's first bytes: quiet on "not mine".
using IdentifyFn = Identification (*)(const std::filesystem::path& path, std::string_view head);

struct FormatSpec {
  std::string name;                     // "GOCAD TSurf", "VTK XML UnstructuredGrid"
  std::vector<std::string> extensions;  // lower case, with the dot: ".ts", ".vtu"
  IdentifyFn identify = nullptr;        // readers only
};

namespace detail {
template <class T>
constexpr ParamType param_type_of() {
  if constexpr (std::is_same_v<T, bool>)
    return ParamType::boolean;
  else if constexpr (std::is_integral_v<T>)
    return ParamType::integer;
  else if constexpr (std::is_floating_point_v<T>)
    return ParamType::real;
  else if constexpr (std::is_same_v<T, std::vector<bool>>)
    return ParamType::boolean_list;
  else if constexpr (std::is_same_v<T, std::vector<std::int64_t>> || std::is_same_v<T, std::vector<int>>)
    return ParamType::integer_list;
  else if constexpr (std::is_same_v<T, std::vector<double>>)
    return ParamType::real_list;
  else if constexpr (std::is_same_v<T, std::vector<std::string>>)
    return ParamType::string_list;
  else
    return ParamType::string;
}
template <class T>
ParamValue to_param_value(T value) {
  if constexpr (std::is_same_v<T, bool>)
    return value;
  else if constexpr (std::is_integral_v<T>)
    return static_cast<std::int64_t>(value);
  else if constexpr (std::is_floating_point_v<T>)
    return static_cast<double>(value);
  else if constexpr (std::is_same_v<T, std::vector<int>>)
    return std::vector<std::int64_t>(value.begin(), value.end());
  else if constexpr (std::is_constructible_v<std::string, T>)
    return std::string(value);
  else
    return value;
}
}  // namespace detail

class BASINMESH_API StageDescriptor {
 public:
  StageDescriptor() = default;
  StageDescriptor(std::string id, std::string summary);

  [[nodiscard]] const std::string& id() const { return id_; }
  [[nodiscard]] std::string_view kind() const;  // "smoothers" of "smoothers.laplacian"
  [[nodiscard]] const std::string& summary() const { return summary_; }
  [[nodiscard]] const std::string& doc() const { return doc_; }
  [[nodiscard]] const std::vector<PortSpec>& inputs() const { return inputs_; }
  [[nodiscard]] const std::vector<PortSpec>& outputs() const { return outputs_; }
  [[nodiscard]] const std::vector<ParamSpec>& params() const { return params_; }
  [[nodiscard]] const FormatSpec* format() const { return format_ ? &*format_ : nullptr; }
  [[nodiscard]] const PortSpec* input(std::string_view name) const;
  [[nodiscard]] const PortSpec* output(std::string_view name) const;
  [[nodiscard]] const ParamSpec* param(std::string_view name) const;

  // Builders, chained: StageDescriptor(id, summary).describe(doc).input<T>(...).param<T>(...).range(...).
  StageDescriptor& describe(std::string doc);
  template <class T>
  StageDescriptor& input(std::string name, std::string doc) {
    return add_input({std::move(name), std::string(T::kTypeName), std::move(doc), false, false});
  }
  template <class T>
  StageDescriptor& optional_input(std::string name, std::string doc) {
    return add_input({std::move(name), std::string(T::kTypeName), std::move(doc), true, false});
  }
  template <class T>
  StageDescriptor& list_input(std::string name, std::string doc) {
    return add_input({std::move(name), std::string(T::kTypeName), std::move(doc), false, true});
  }
  template <class T>
  StageDescriptor& output(std::string name, std::string doc) {
    return add_output({std::move(name), std::string(T::kTypeName), std::move(doc), false, false});
  }
  // A parameter with a default; `required_param` for one without.
  template <class T>
  StageDescriptor& param(std::string name, T default_value, std::string doc) {
    return add_param(std::move(name), detail::param_type_of<T>(), detail::to_param_value(std::move(default_value)),
                     std::move(doc));
  }
  template <class T>
  StageDescriptor& required_param(std::string name, std::string doc) {
    return add_param(std::move(name), detail::param_type_of<T>(), std::nullopt, std::move(doc));
  }
  // A choice parameter whose values name the enum values of `choices`; read it with Params::choice().
  template <class E>
  StageDescriptor& choice_param(std::string name, const EnumChoices<E>& choices, E default_value, std::string doc) {
    param<std::string>(std::move(name), std::string(choices.name(default_value)), std::move(doc));
    return this->choices(choices.names());
  }
  // A file path, resolved against the workflow's folder (every reader and writer calls it `path`).
  StageDescriptor& path_param(std::string name, std::string doc);
  // Modifiers of the parameter added last.
  StageDescriptor& choices(std::vector<std::string> values);  // turns a string into a choice
  StageDescriptor& range(double min, double max);
  StageDescriptor& min(double value);
  StageDescriptor& items(std::size_t min_items, std::size_t max_items);
  StageDescriptor& unit(std::string unit);
  StageDescriptor& file_format(FormatSpec format);

 private:
  StageDescriptor& add_input(PortSpec port);
  StageDescriptor& add_output(PortSpec port);
  StageDescriptor& add_param(std::string name, ParamType type, std::optional<ParamValue> value, std::string doc);
  ParamSpec& last_param();

  std::string id_, summary_, doc_;
  std::vector<PortSpec> inputs_, outputs_;
  std::vector<ParamSpec> params_;
  std::optional<FormatSpec> format_;
};

}  // namespace basinmesh
