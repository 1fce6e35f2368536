#pragma once
// A struct's options described once. Each option has a key, a help line, a kind and how it reads
// and writes its field as JSON; one table then gives the JSON codec (setup.json, a session's
// configuration), the keys with their help, and the value of a flag typed on a command line
// (apps/mlei/option_flags.hpp). Options holding options of their own (an experiment's BO options)
// nest: their keys are the inner table's, under the outer key.
//
//   const OptionTable<Run> table("run options", {
//       plain_option<Run, int>("replicates", "replicates per variant", [](Run& r) -> int& { return r.replicates; }),
//       named_option<Run>("kernel", "se or matern52", [](Run& r) -> auto& { return r.kernel; }, parse_kernel),
//   });
//   Run r = table.from_json(nlohmann::json::parse(text), Run{});
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "mlei/core/error.hpp"

namespace mlei {

/// What a value of an option is; a command-line flag's text is read by its kind.
enum class OptionKind { kBool, kInt, kUnsigned, kNumber, kText, kInts, kNumbers, kTexts, kObject };
/// "bool", "int", "unsigned", "number", "text", "ints", "numbers", "texts" or "object".
std::string to_string(OptionKind kind);

/// The values a number (or each number of a list) may take: finite, and within [min, max], an end
/// excluded when it is open. The default admits every finite number.
struct OptionRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;

  static OptionRange at_least(double v) { return {v, std::numeric_limits<double>::infinity(), false, false}; }
  static OptionRange above(double v) { return {v, std::numeric_limits<double>::infinity(), true, false}; }
  static OptionRange closed(double lo, double hi) { return {lo, hi, false, false}; }
  /// (lo, hi]
  static OptionRange above_up_to(double lo, double hi) { return {lo, hi, true, false}; }

  bool contains(double v) const;
  /// ">= 0", "> 0", "in [0, 1]", "in (0, 1]", or "finite".
  std::string text() const;
};

/// One option's key, help, kind and range, with the nested options' under `key.inner_key`.
struct OptionInfo {
  std::string key;
  std::string help;
  OptionKind kind = OptionKind::kText;
  std::optional<OptionRange> range{};  ///< numbers only
};

template <class T>
struct OptionField {
  std::string key;
  std::string help;
  OptionKind kind = OptionKind::kText;
  std::function<nlohmann::json(const T&)> get;
  std::function<void(T&, const nlohmann::json&)> set;
  /// The nested options of a kObject field (empty for the others).
  std::function<std::vector<OptionInfo>()> inner;
  /// The values a number field (or each number of a list) may take; none: any.
  std::optional<OptionRange> range{};
};

/// `fields` with the ranges of `ranges` (by key), the one place a table states them: from_json and
/// OptionTable::check_ranges refuse a value outside its range. A key that is
/// not a field's is a programming error (std::logic_error).
template <class T>
std::vector<OptionField<T>> with_ranges(std::vector<OptionField<T>> fields,
                                        const std::map<std::string, OptionRange>& ranges) {
  for (const auto& [key, range] : ranges) {
    bool found = false;
    for (OptionField<T>& f : fields)
      if (f.key == key) f.range = range, found = true;
    if (!found) throw std::logic_error("option ranges: no option '" + key + "'");
  }
  return fields;
}

/// Throws InputError "<what>: '<key>' must be <range> (got <value>)" for a number of `value` (a
/// number or a list of them) outside `range`.
void require_in_range(const std::string& what, const std::string& key, const OptionRange& range,
                      const nlohmann::json& value);

template <class T>
class OptionTable {
 public:
  /// `what` names the options in every error ("BO options: unknown option 'x' ...").
  OptionTable(std::string what, std::vector<OptionField<T>> fields)
      : what_(std::move(what)), fields_(std::move(fields)) {}

  const std::string& what() const { return what_; }
  const std::vector<OptionField<T>>& fields() const { return fields_; }

  /// The field of `key`, or nullptr.
  const OptionField<T>* find(const std::string& key) const {
    for (const OptionField<T>& f : fields_)
      if (f.key == key) return &f;
    return nullptr;
  }

  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    for (const OptionField<T>& f : fields_) out.push_back(f.key);
    return out;
  }

  /// Every option, the nested ones flattened to "outer.inner" keys, in the table's order.
  std::vector<OptionInfo> describe() const {
    std::vector<OptionInfo> out;
    for (const OptionField<T>& f : fields_) {
      out.push_back({f.key, f.help, f.kind, f.range});
      if (!f.inner) continue;
      for (OptionInfo i : f.inner()) {
        i.key = f.key + "." + i.key;
        out.push_back(std::move(i));
      }
    }
    return out;
  }

  /// Every key with the value `value` has.
  nlohmann::json to_json(const T& value) const {
    nlohmann::json out = nlohmann::json::object();
    for (const OptionField<T>& f : fields_) out[f.key] = f.get(value);
    return out;
  }

  /// `base` with the fields `config` names set to its values (a nested object only changes the
  /// inner keys it names). Throws InputError naming the key for an unknown key (listing the known
  /// ones), a value of the wrong JSON type or one its field refuses.
  T from_json(const nlohmann::json& config, T base) const {
    require(config.is_object(), what_ + ": the configuration must be a JSON object of option: value");
    for (auto it = config.begin(); it != config.end(); ++it) {
      const OptionField<T>* field = find(it.key());
      if (!field) {
        std::string known;
        for (const OptionField<T>& f : fields_) known += (known.empty() ? "" : ", ") + f.key;
        throw InputError(what_ + ": unknown option '" + it.key() + "' (known: " + known + ")");
      }
      try {
        field->set(base, it.value());
      } catch (const nlohmann::json::exception&) {
        const nlohmann::json example = field->get(T{});
        throw InputError(what_ + ": '" + it.key() + "' has the wrong type (" + it.value().dump() + "; it is " +
                         example.type_name() + ", e.g. " + example.dump() + ")");
      } catch (const InputError& e) {
        throw InputError(what_ + ": '" + it.key() + "': " + e.what());
      }
      if (field->range) require_in_range(what_, field->key, *field->range, field->get(base));
    }
    return base;
  }

  /// Throws InputError (require_in_range) for the first field of `value` outside its range: the
  /// ranges' one check, for values made in code as for values read from JSON.
  void check_ranges(const T& value) const {
    for (const OptionField<T>& f : fields_)
      if (f.range) require_in_range(what_, f.key, *f.range, f.get(value));
  }

 private:
  std::string what_;
  std::vector<OptionField<T>> fields_;
};

namespace option_detail {

template <class V>
constexpr OptionKind kind_of() {
  if constexpr (std::is_same_v<V, bool>)
    return OptionKind::kBool;
  else if constexpr (std::is_integral_v<V> && std::is_unsigned_v<V>)
    return OptionKind::kUnsigned;
  else if constexpr (std::is_integral_v<V>)
    return OptionKind::kInt;
  else if constexpr (std::is_floating_point_v<V>)
    return OptionKind::kNumber;
  else if constexpr (std::is_same_v<V, std::vector<int>>)
    return OptionKind::kInts;
  else if constexpr (std::is_same_v<V, std::vector<double>>)
    return OptionKind::kNumbers;
  else if constexpr (std::is_same_v<V, std::vector<std::string>>)
    return OptionKind::kTexts;
  else
    return OptionKind::kText;
}

// nlohmann converts 2.5 to the int 2 and -1 to a huge unsigned, and reads [1, "a"] into nothing
// sensible: refuse each as a wrong type before the conversion.
inline void check_kind(OptionKind kind, const nlohmann::json& v) {
  const auto wrong = [&v] { throw nlohmann::json::type_error::create(302, "wrong type", &v); };
  const auto each = [&](auto ok) {
    if (!v.is_array()) wrong();
    for (const nlohmann::json& e : v)
      if (!ok(e)) wrong();
  };
  switch (kind) {
    case OptionKind::kInt:
      if (!v.is_number_integer()) wrong();
      break;
    case OptionKind::kUnsigned:
      if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0)) wrong();
      break;
    case OptionKind::kInts:
      each([](const nlohmann::json& e) { return e.is_number_integer(); });
      break;
    case OptionKind::kNumbers:
      each([](const nlohmann::json& e) { return e.is_number(); });
      break;
    case OptionKind::kTexts:
      each([](const nlohmann::json& e) { return e.is_string(); });
      break;
    default:
      break;
  }
}

}  // namespace option_detail

/// A field of C++ type V read and written as JSON as it is; `member(t)` returns a V&.
template <class T, class V, class Member>
OptionField<T> plain_option(std::string key, std::string help, Member member) {
  constexpr OptionKind kind = option_detail::kind_of<V>();
  return {std::move(key),
          std::move(help),
          kind,
          [member](const T& t) { return nlohmann::json(member(const_cast<T&>(t))); },
          [member](T& t, const nlohmann::json& v) {
            option_detail::check_kind(kind, v);
            member(t) = v.template get<V>();
          },
          {}};
}

/// An enum (or any named) field: written with to_string, read with `parse` (which throws InputError
/// listing the names).
template <class T, class Member, class Parse>
OptionField<T> named_option(std::string key, std::string help, Member member, Parse parse) {
  return {std::move(key),
          std::move(help),
          OptionKind::kText,
          [member](const T& t) { return nlohmann::json(to_string(member(const_cast<T&>(t)))); },
          [member, parse](T& t, const nlohmann::json& v) { member(t) = parse(v.template get<std::string>()); },
          {}};
}

/// A field holding options of its own, written as a JSON object by `table` (a function returning
/// the inner OptionTable, so that a table built at run time can nest).
template <class T, class Inner, class Member, class Table>
OptionField<T> nested_option(std::string key, std::string help, Member member, Table table) {
  return {std::move(key),
          std::move(help),
          OptionKind::kObject,
          [member, table](const T& t) { return table().to_json(member(const_cast<T&>(t))); },
          [member, table](T& t, const nlohmann::json& v) {
            Inner& inner = member(t);
            inner = table().from_json(v, inner);
          },
          [table] { return table().describe(); }};
}

/// A command-line flag's text as the JSON value of an option of `kind`: true/false (also 1/0,
/// yes/no, on/off) for kBool, a number, the text itself, or a comma-separated list. Throws
/// InputError naming `flag` and what it expected.
nlohmann::json option_value_from_text(OptionKind kind, const std::string& text, const std::string& flag);

/// The value at `path` ("outer.inner") of a JSON object written by to_json; null when absent.
nlohmann::json option_at(const nlohmann::json& options, const std::string& path);

/// `path` ("outer.inner") of `options` set to `value`, the objects on the way created.
void set_option_at(nlohmann::json& options, const std::string& path, nlohmann::json value);

}  // namespace mlei
