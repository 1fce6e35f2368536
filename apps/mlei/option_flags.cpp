#include "option_flags.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "mlei/core/error.hpp"

namespace mlei::cli {
namespace {

// A JSON value as a user types it: text without quotes, a list comma-separated.
std::string as_typed(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) {
    std::string out;
    for (const nlohmann::json& e : v) out += (out.empty() ? "" : ",") + as_typed(e);
    return out.empty() ? "none" : out;
  }
  return v.dump();
}

// `text` with each line longer than `width` broken at spaces; a continuation starts under the
// line's description column (after its first run of two spaces, as in a table of names), else
// under its first word.
std::string wrapped(const std::string& text, std::size_t width) {
  std::istringstream lines(text);
  std::string out, line;
  bool first = true;
  while (std::getline(lines, line)) {
    if (!first) out += "\n";
    first = false;
    const std::size_t start = line.find_first_not_of(' ');
    std::size_t column = start == std::string::npos ? 0 : start;
    const std::size_t gap = start == std::string::npos ? std::string::npos : line.find("  ", start);
    if (gap != std::string::npos && line.find_first_not_of(' ', gap) != std::string::npos)
      column = line.find_first_not_of(' ', gap);
    while (line.size() > width) {
      std::size_t cut = line.rfind(' ', width);
      if (cut == std::string::npos || cut <= column) cut = line.find(' ', width);
      if (cut == std::string::npos) break;
      out += line.substr(0, cut) + "\n";
      line = std::string(column, ' ') + line.substr(cut + 1);
    }
    out += line;
  }
  return out;
}

// A help line starts with a capital unless its first word is a name: a value the option takes
// ("se (squared exponential) or matern52", "paper: ..."), or an identifier (sigma_f, ei-combined).
std::string capitalised(std::string help) {
  const std::size_t end = help.find(' ');
  const std::string word = help.substr(0, end);
  bool plain = !word.empty();
  for (char c : word) plain = plain && (std::isalpha(static_cast<unsigned char>(c)) || c == '-');
  const std::string rest = end == std::string::npos ? "" : help.substr(end);
  const bool names_a_value = rest.rfind(" (", 0) == 0 || rest.rfind(" or ", 0) == 0;
  if (plain && !names_a_value) help[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(help[0])));
  return help;
}

const char* type_name(OptionKind kind) {
  switch (kind) {
    case OptionKind::kBool:
      return "BOOL";
    case OptionKind::kInt:
      return "INT";
    case OptionKind::kUnsigned:
      return "UINT";
    case OptionKind::kNumber:
      return "FLOAT";
    case OptionKind::kInts:
      return "INT";
    case OptionKind::kNumbers:
      return "FLOAT";
    case OptionKind::kObject:
      return "JSON";
    default:
      return "TEXT";
  }
}

}  // namespace

OptionFlags::OptionFlags(std::vector<OptionInfo> options, std::function<nlohmann::json(experiments::Protocol)> defaults)
    : options_(std::move(options)), defaults_(std::move(defaults)) {}

void OptionFlags::add(CLI::App& cmd, const std::vector<FlagSpec>& flags) {
  const nlohmann::json ours = defaults_(experiments::Protocol::kMlei);
  const nlohmann::json paper = defaults_(experiments::Protocol::kPaper);
  for (const FlagSpec& spec : flags) {
    const OptionInfo* info = nullptr;
    for (const OptionInfo& o : options_)
      if (o.key == spec.key) info = &o;
    if (!info) throw std::logic_error("flag " + spec.flag + ": no option '" + spec.key + "'");
    auto entry = std::make_unique<Entry>(Entry{spec, info->kind, nullptr, {}, "", false});
    std::string help = capitalised(spec.help.empty() ? info->help : spec.help);
    const nlohmann::json ours_value = option_at(ours, spec.key), paper_value = option_at(paper, spec.key);
    if (!spec.is_switch && !ours_value.is_null()) {
      help += " (default: " + (spec.shown_default.empty() ? as_typed(ours_value) : spec.shown_default);
      if (paper_value != ours_value && spec.key != "protocol")
        help += "; with --protocol paper: " + as_typed(paper_value);
      if (info->range) help += "; " + info->range->text();
      help += ")";
    }
    help = wrapped(help, 100);
    if (spec.is_switch) {
      entry->option = cmd.add_flag(spec.flag, entry->on, help);
    } else if (info->kind == OptionKind::kInts || info->kind == OptionKind::kNumbers ||
               info->kind == OptionKind::kTexts) {
      entry->option = cmd.add_option(spec.flag, entry->values, help)->delimiter(',')->type_name(type_name(info->kind));
    } else {
      // A string, not a vector: CLI11 would read a value in brackets ("[{...}]", a JSON array) as a list.
      entry->option = cmd.add_option(spec.flag, entry->text, help)
                          ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
                          ->type_name(type_name(info->kind));
    }
    entries_.push_back(std::move(entry));
  }
}

nlohmann::json OptionFlags::given() const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& e : entries_) {
    if (e->option->count() == 0) continue;
    if (e->spec.is_switch) {
      set_option_at(out, e->spec.key, e->on);
      continue;
    }
    const bool list = e->kind == OptionKind::kInts || e->kind == OptionKind::kNumbers || e->kind == OptionKind::kTexts;
    std::string text = list ? "" : e->text;  // a flag given twice: the last
    if (list)
      for (const std::string& v : e->values) text += (text.empty() ? "" : ",") + v;
    set_option_at(out, e->spec.key, option_value_from_text(e->kind, text, e->spec.flag));
  }
  return out;
}

nlohmann::json OptionFlags::configuration(const std::string& path, const std::vector<std::string>& keys,
                                          const std::function<nlohmann::json(experiments::Protocol)>& settings) const {
  nlohmann::json flags = given();
  for (const auto& e : entries_) {
    const std::string& key = e->spec.key;
    if (e->option->count() == 0 || !key.ends_with("gap_stds")) continue;
    const std::string weights = key.substr(0, key.size() - 4) + "weights";  // "...gap_stds" -> "...gap_weights"
    if (option_at(flags, weights).is_null()) set_option_at(flags, weights, nlohmann::json::array());
  }
  return experiments::layer_configuration(path.empty() ? nlohmann::json::object() : read_configuration(path, keys),
                                          flags, settings);
}

nlohmann::json read_configuration(const std::string& path, const std::vector<std::string>& keys) {
  std::ifstream in(path);
  require(in.good(), "--config " + path + ": cannot read the file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError("--config " + path + ": not JSON (" + e.what() + ")");
  }
  require(j.is_object(), "--config " + path + ": expected a JSON object (a setup.json, or an object of options)");
  if (!j.contains("options")) return j;
  require(j["options"].is_object(), "--config " + path + ": \"options\" must be an object");
  // A setup.json holds every option of its run; one written before 0.8.0 lacks some (the case, the
  // prior maps' settings), and running it with their defaults would silently be another run.
  std::string missing;
  for (const std::string& key : keys)
    if (!j["options"].contains(key)) missing += (missing.empty() ? "" : ", ") + key;
  require(missing.empty(), "--config " + path + ": this setup.json lacks options (" + missing +
                               "): it was written before mlei 0.8.0; give them as flags, or its options without "
                               "the \"options\" wrapper to use the defaults for them");
  return j["options"];
}

void add_config_flag(CLI::App& cmd, std::string& path, const std::string& keys, bool has_protocols) {
  std::string help =
      "Run with the options of this file: a setup.json this command wrote (its \"options\"), or a JSON "
      "object of some of them (" +
      keys + "); a flag given beside it replaces the file's value";
  if (has_protocols) help += ", and --protocol first replaces every setting the protocols differ on";
  cmd.add_option("--config", path, wrapped(help, 100));
}

}  // namespace mlei::cli
