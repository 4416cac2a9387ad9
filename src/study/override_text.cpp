#include "study/override_text.hpp"

#include <fmt/format.h>

#include "config/config_error.hpp"
#include "config/param_table.hpp"

namespace finepack {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (ch == '\n') {
      out += "\\n";
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

// fmt's "{}" is the shortest text that reads back to the same double; TOML
// needs a '.' or an exponent to keep it a float.
std::string float_text(double v) {
  std::string t = fmt::format("{}", v);
  if (t.find_first_of(".eEn") == std::string::npos) t += ".0";  // 'n': inf, nan
  return t;
}

}  // namespace

std::string override_text(const toml::node& value) {
  if (const auto* s = value.as_string()) return quoted(s->get());
  if (const auto* i = value.as_integer()) return fmt::format("{}", i->get());
  if (const auto* f = value.as_floating_point()) return float_text(f->get());
  if (const auto* b = value.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = value.as_array()) {
    std::string out = "[";
    for (std::size_t k = 0; k < a->size(); ++k) {
      if (k) out += ", ";
      out += override_text(*a->get(k));
    }
    return out + "]";
  }
  throw ConfigError("only strings, numbers, booleans and arrays of them can set a config key");
}

std::string value_label(const toml::node& value) {
  std::string raw;
  if (const auto* s = value.as_string())
    raw = s->get();
  else if (const auto* f = value.as_floating_point())
    raw = fmt::format("{}", f->get());
  else if (const auto* a = value.as_array()) {
    for (std::size_t k = 0; k < a->size(); ++k) {
      if (k) raw += '-';
      raw += value_label(*a->get(k));
    }
  } else
    raw = override_text(value);
  // Keep it usable as (part of) a folder name.
  std::string out;
  for (char ch : raw) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '.' || ch == '-' || ch == '+';
    out += ok ? ch : '-';
  }
  return out;
}

void flatten_overrides(const toml::table& table, const std::string& prefix,
                       const std::string& origin, std::vector<Override>& out) {
  for (const auto& [k, node] : table) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = node.as_table(); sub && !find_param(key)) {
      flatten_overrides(*sub, key, origin, out);
      continue;
    }
    if (!find_param(key)) {
      throw ConfigError(
          fmt::format("{}: unknown config key '{}'; did you mean '{}'? (`finepack params` "
                      "lists every key)",
                      where(origin, node), key, nearest_param(key)));
    }
    try {
      out.push_back({key, override_text(node)});
    } catch (const ConfigError& e) {
      throw ConfigError(fmt::format("{}: '{}': {}", where(origin, node), key, e.what()));
    }
  }
}

}  // namespace finepack
