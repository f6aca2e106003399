#include "client/run_query.h"

#include <algorithm>
#include <cctype>

#include "fsdyn/v1/runs.pb.h"

namespace fsdyn::client {

std::map<std::string, std::string> parse_labels(const std::vector<std::string>& items,
                                                std::vector<FieldViolation>& violations) {
  std::map<std::string, std::string> labels;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      violations.push_back({"--label", "\"" + item + "\" must be key=value with a non-empty key"});
      continue;
    }
    const std::string key = item.substr(0, eq);
    const bool key_ok = std::all_of(key.begin(), key.end(), [](unsigned char c) {
      return std::isalnum(c) || c == '_' || c == '-' || c == '.' || c == '/';
    });
    if (!key_ok) {
      violations.push_back({"--label", "key \"" + key + "\" may contain only letters, digits and _ - . /"});
      continue;
    }
    labels[key] = item.substr(eq + 1);
  }
  return labels;
}

std::optional<std::string> normalize_state(const std::string& state) {
  std::string upper(state);
  std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return std::toupper(c); });
  fsdyn::v1::Run::State value{};
  if (upper == "STATE_UNSPECIFIED" || !fsdyn::v1::Run::State_Parse(upper, &value)) return std::nullopt;
  return upper;
}

std::string quote(const std::string& value) {
  std::string out = "\"";
  for (char c : value) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string build_filter(const std::optional<std::string>& state, const std::optional<std::string>& kind,
                         const std::map<std::string, std::string>& labels) {
  std::vector<std::string> terms;
  if (state) terms.push_back("state = " + *state);
  if (kind) terms.push_back("kind = " + quote(*kind));
  for (const auto& [k, v] : labels) terms.push_back("labels." + k + " = " + quote(v));
  std::string out;
  for (size_t i = 0; i < terms.size(); ++i) out += (i ? " AND " : "") + terms[i];
  return out;
}

}  // namespace fsdyn::client
