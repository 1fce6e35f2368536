#include "mlei/qd/emitter.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "mlei/core/enum_names.hpp"
#include "mlei/core/error.hpp"
#include "mlei/qd/cma_emitter.hpp"
#include "mlei/qd/iso_line_emitter.hpp"
#include "mlei/qd/mutation_emitter.hpp"

namespace mlei::qd {
namespace {

using nlohmann::json;

constexpr NameTable<EmitterKind, 4> kKinds{{{EmitterKind::kMutation, "mutation"},
                                            {EmitterKind::kIsoLine, "iso-line"},
                                            {EmitterKind::kCmaMe, "cma-me"},
                                            {EmitterKind::kCmaMae, "cma-mae"}}};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\n") - b + 1);
}

std::size_t parse_count(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  unsigned long long n = 0;
  try {
    n = std::stoull(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || text[0] == '-' || n < 1)
    throw InputError(what + ": '" + text + "' is not a positive count of emitters");
  return static_cast<std::size_t>(n);
}

// KIND[:COUNT],KIND[:COUNT],...
std::vector<EmitterOptions> parse_list(const std::string& text, const std::string& what) {
  std::vector<EmitterOptions> out;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find(',', begin);
    if (end == std::string::npos) end = text.size();
    const std::string item = trim(text.substr(begin, end - begin));
    if (item.empty()) throw InputError(what + ": empty emitter in '" + text + "'");
    const std::size_t colon = item.find(':');
    EmitterOptions e;
    e.kind = parse_emitter_kind(trim(item.substr(0, colon)), what);
    if (colon != std::string::npos) e.count = parse_count(trim(item.substr(colon + 1)), what);
    out.push_back(e);
    begin = end + 1;
  }
  return out;
}

double number(const json& v, const std::string& key, const std::string& what) {
  if (!v.is_number()) throw InputError(what + ": \"" + key + "\" must be a number");
  return v.get<double>();
}

std::size_t count_field(const json& v, const std::string& key, const std::string& what, bool zero_allowed) {
  if (!v.is_number_unsigned() || (!zero_allowed && v.get<std::size_t>() == 0))
    throw InputError(what + ": \"" + key + "\" must be " + (zero_allowed ? "a count (0 or more)" : "a positive count"));
  return v.get<std::size_t>();
}

bool parse_es(const json& v, const std::string& what) {
  if (v.is_string() && v.get<std::string>() == "cma-es") return false;
  if (v.is_string() && v.get<std::string>() == "sep-cma-es") return true;
  throw InputError(what + ": \"es\" must be \"cma-es\" or \"sep-cma-es\"");
}

EmitterOptions parse_object(const json& o, const std::string& what) {
  if (!o.is_object()) throw InputError(what + ": each emitter must be a JSON object");
  EmitterOptions e;
  if (!o.contains("kind") || !o["kind"].is_string()) throw InputError(what + ": every emitter needs a \"kind\"");
  for (const auto& [key, v] : o.items()) {
    if (key == "kind")
      e.kind = parse_emitter_kind(v.get<std::string>(), what);
    else if (key == "count")
      e.count = count_field(v, key, what, false);
    else if (key == "batch")
      e.batch = count_field(v, key, what, true);
    else if (key == "sigma_iso")
      e.sigma_iso = number(v, key, what);
    else if (key == "sigma_line")
      e.sigma_line = number(v, key, what);
    else if (key == "sigma0")
      e.sigma0 = number(v, key, what);
    else if (key == "x0")
      e.x0 = number(v, key, what);
    else if (key == "es")
      e.separable = parse_es(v, what);
    else
      throw InputError(what + ": unknown emitter key \"" + key +
                       "\" (known: kind, count, batch, sigma_iso, sigma_line, sigma0, x0, es)");
  }
  return e;
}

}  // namespace

std::string to_string(EmitterKind kind) { return name_of(kKinds, kind); }
EmitterKind parse_emitter_kind(const std::string& name, const std::string& what) {
  return parse_name(kKinds, name, "emitter", what);
}

bool uses_cma(EmitterKind kind) { return kind == EmitterKind::kCmaMe || kind == EmitterKind::kCmaMae; }

void EmitterOptions::validate() const {
  const std::string name = "emitter " + to_string(kind);
  require(count >= 1, name + ": count must be at least 1");
  require(std::isfinite(sigma_iso) && sigma_iso >= 0, name + ": sigma_iso must be finite and non-negative");
  require(std::isfinite(sigma_line) && sigma_line >= 0, name + ": sigma_line must be finite and non-negative");
  require(std::isfinite(sigma0) && sigma0 > 0, name + ": sigma0 must be positive");
  require(std::isfinite(x0) && x0 >= 0 && x0 <= 1, name + ": x0 must be in [0, 1] (genomes live there)");
}

void Emitter::restore(const std::vector<double>& state) {
  if (!state.empty()) throw InputError("this emitter keeps no state, but the checkpoint holds some");
}

std::unique_ptr<Emitter> make_emitter(const EmitterOptions& options, const VariationOptions& variation,
                                      int genome_size) {
  switch (options.kind) {
    case EmitterKind::kMutation:
      return std::make_unique<MutationEmitter>(variation, genome_size);
    case EmitterKind::kIsoLine:
      return std::make_unique<IsoLineEmitter>(options.sigma_iso, options.sigma_line, options.x0, genome_size);
    case EmitterKind::kCmaMe:
    case EmitterKind::kCmaMae:
      return std::make_unique<CmaEmitter>(options, genome_size);
  }
  throw Error("make_emitter: unknown emitter kind");
}

std::vector<EmitterSlot> emitter_slots(const std::vector<EmitterOptions>& emitters, std::size_t batch) {
  require(!emitters.empty(), "MAP-Elites needs at least one emitter");
  std::size_t sharing = 0;
  for (const EmitterOptions& e : emitters)
    if (e.batch == 0) sharing += e.count;
  std::vector<EmitterSlot> slots;
  std::size_t shared = 0;
  for (const EmitterOptions& e : emitters) {
    for (std::size_t c = 0; c < e.count; ++c) {
      std::size_t n = e.batch;
      if (n == 0) {
        // The remainder goes to the first sharers, so the shares add up to the batch.
        n = batch / sharing + (shared < batch % sharing ? 1 : 0);
        ++shared;
      }
      if (n == 0)
        throw InputError("a batch of " + std::to_string(batch) + " genomes cannot be shared among " +
                         std::to_string(sharing) + " emitters (raise --batch or set each emitter's batch)");
      slots.push_back({e, n});
    }
  }
  return slots;
}

std::vector<EmitterOptions> parse_emitters(const std::string& text, const std::string& what) {
  const std::string t = trim(text);
  if (t.empty()) throw InputError(what + ": no emitter given");
  std::vector<EmitterOptions> out;
  if (t.front() == '[' || t.front() == '{') {
    json j;
    try {
      j = json::parse(t);
    } catch (const json::exception& e) {
      throw InputError(what + ": not valid JSON: " + e.what());
    }
    if (j.is_object()) j = json::array({j});
    for (const json& o : j) out.push_back(parse_object(o, what));
  } else {
    out = parse_list(t, what);
  }
  if (out.empty()) throw InputError(what + ": no emitter given");
  for (const EmitterOptions& e : out) {
    try {
      e.validate();
    } catch (const InputError& err) {
      throw InputError(what + ": " + err.what());
    }
  }
  return out;
}

json emitters_value(const std::vector<EmitterOptions>& emitters) {
  json out = json::array();
  for (const EmitterOptions& e : emitters)
    out.push_back({{"kind", to_string(e.kind)},
                   {"count", e.count},
                   {"batch", e.batch},
                   {"sigma_iso", e.sigma_iso},
                   {"sigma_line", e.sigma_line},
                   {"sigma0", e.sigma0},
                   {"x0", e.x0},
                   {"es", e.separable ? "sep-cma-es" : "cma-es"}});
  return out;
}

std::string emitters_json(const std::vector<EmitterOptions>& emitters) { return emitters_value(emitters).dump(); }

std::vector<EmitterOptions> emitters_from_value(const json& value, const std::string& what) {
  return parse_emitters(value.is_string() ? value.get<std::string>() : value.dump(), what);
}

}  // namespace mlei::qd
