#include "server/run_filter.h"

#include <cctype>
#include <ctime>
#include <vector>

namespace fsdyn::server {

namespace {

struct Token {
  std::string text;
  bool quoted = false;
};

// Splits into words, quoted strings and operators.
bool tokenize(const std::string& s, std::vector<Token>* out, std::string* error) {
  size_t i = 0;
  while (i < s.size()) {
    char c = s[i];
    if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
    if (c == '"') {
      size_t j = s.find('"', i + 1);
      if (j == std::string::npos) { *error = "unterminated string starting at position " + std::to_string(i); return false; }
      out->push_back({s.substr(i + 1, j - i - 1), true});
      i = j + 1;
      continue;
    }
    if (c == '=' || c == '!' || c == '<' || c == '>') {
      std::string op(1, c);
      if (i + 1 < s.size() && s[i + 1] == '=') op += '=';
      if (op == "!") { *error = "unknown operator '!' (use !=)"; return false; }
      out->push_back({op, false});
      i += op.size();
      continue;
    }
    size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j])) && s[j] != '=' && s[j] != '!' && s[j] != '<' &&
           s[j] != '>' && s[j] != '"')
      ++j;
    out->push_back({s.substr(i, j - i), false});
    i = j;
  }
  return true;
}

bool parse_state(std::string v, storage::RunState* out) {
  for (auto& ch : v) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  static const std::pair<const char*, storage::RunState> names[] = {
      {"QUEUED", storage::RunState::kQueued},       {"RUNNING", storage::RunState::kRunning},
      {"CANCELLING", storage::RunState::kCancelling}, {"SUCCEEDED", storage::RunState::kSucceeded},
      {"FAILED", storage::RunState::kFailed},       {"CANCELLED", storage::RunState::kCancelled}};
  for (const auto& [n, s] : names)
    if (v == n) { *out = s; return true; }
  return false;
}

}  // namespace

bool parse_rfc3339(const std::string& text, storage::Micros* out) {
  // YYYY-MM-DDTHH:MM:SS[.ffffff](Z|+hh:mm|-hh:mm)
  std::tm tm{};
  int consumed = 0;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%n", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour, &tm.tm_min,
                  &tm.tm_sec, &consumed) != 6)
    return false;
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  size_t pos = static_cast<size_t>(consumed);
  int64_t micros = 0;
  if (pos < text.size() && text[pos] == '.') {
    ++pos;
    int digits = 0;
    while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos]))) {
      if (digits < 6) micros = micros * 10 + (text[pos] - '0'), ++digits;
      ++pos;
    }
    while (digits < 6) micros *= 10, ++digits;
  }
  int64_t offset_s = 0;
  if (pos < text.size() && (text[pos] == 'Z' || text[pos] == 'z')) {
    ++pos;
  } else if (pos < text.size() && (text[pos] == '+' || text[pos] == '-')) {
    int hh = 0, mm = 0;
    if (std::sscanf(text.c_str() + pos + 1, "%2d:%2d", &hh, &mm) != 2) return false;
    offset_s = (hh * 3600 + mm * 60) * (text[pos] == '+' ? 1 : -1);
    pos += 6;
  } else {
    return false;
  }
  if (pos != text.size()) return false;
  const time_t t = timegm(&tm);
  *out = (static_cast<int64_t>(t) - offset_s) * 1000000 + micros;
  return true;
}

namespace {
// The problem of a filter, or "" when it parses.
std::string filter_problem(const std::string& filter, storage::RunQuery* q) {
  std::vector<Token> tokens;
  std::string error;
  if (!tokenize(filter, &tokens, &error)) return error;
  size_t i = 0;
  while (i < tokens.size()) {
    if (i + 3 > tokens.size())
      return "incomplete comparison at '" + tokens[i].text + "' (expected: field operator value)";
    const Token& field = tokens[i];
    const Token& op = tokens[i + 1];
    const Token& value = tokens[i + 2];
    i += 3;
    if (field.quoted) return "a field name cannot be quoted: \"" + field.text + "\"";
    if (field.text == "kind") {
      if (op.text != "=") return "kind supports only '=', got '" + op.text + "'";
      q->kind = value.text;
    } else if (field.text == "state") {
      if (op.text != "=") return "state supports only '=', got '" + op.text + "'";
      storage::RunState s;
      if (!parse_state(value.text, &s))
        return "unknown state '" + value.text + "' (QUEUED, RUNNING, CANCELLING, SUCCEEDED, FAILED, CANCELLED)";
      q->states.push_back(s);
    } else if (field.text.rfind("labels.", 0) == 0 && field.text.size() > 7) {
      if (op.text != "=") return "labels support only '=', got '" + op.text + "'";
      q->labels[field.text.substr(7)] = value.text;
    } else if (field.text == "create_time") {
      storage::Micros t;
      if (!parse_rfc3339(value.text, &t)) return "create_time needs an RFC 3339 timestamp, got '" + value.text + "'";
      if (op.text == ">" || op.text == ">=") q->created_after = op.text == ">" ? t : t - 1;
      else if (op.text == "<" || op.text == "<=") q->created_before = op.text == "<" ? t : t + 1;
      else return "create_time supports > >= < <=, got '" + op.text + "'";
    } else if (field.text == "priority") {
      char* end = nullptr;
      long p = std::strtol(value.text.c_str(), &end, 10);
      if (value.text.empty() || *end != '\0') return "priority needs an integer, got '" + value.text + "'";
      if (op.text == ">=") q->min_priority = static_cast<int>(p);
      else if (op.text == ">") q->min_priority = static_cast<int>(p) + 1;
      else return "priority supports > and >=, got '" + op.text + "'";
    } else {
      return "unknown filter field '" + field.text + "' (kind, state, labels.KEY, create_time, priority)";
    }
    if (i < tokens.size()) {
      if (tokens[i].quoted || tokens[i].text != "AND")
        return "expected AND between comparisons, got '" + tokens[i].text + "' (OR is not supported)";
      ++i;
      if (i == tokens.size()) return "filter ends with AND";
    }
  }
  return "";
}

std::string order_problem(const std::string& order_by, storage::RunQuery* q) {
  std::string s;
  for (char c : order_by) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.erase(0, 1);
  if (s.empty() || s == "create_time desc") q->order = storage::RunQuery::Order::kCreateTimeDesc;
  else if (s == "create_time" || s == "create_time asc") q->order = storage::RunQuery::Order::kCreateTimeAsc;
  else if (s == "priority desc") q->order = storage::RunQuery::Order::kPriorityDesc;
  else return "unsupported order_by '" + order_by + "' (create_time desc, create_time, priority desc)";
  return "";
}

}  // namespace

Status parse_run_filter(const std::string& filter, storage::RunQuery* query) {
  const std::string problem = filter_problem(filter, query);
  if (problem.empty()) return Status::Ok();
  return Status::InvalidArgument("filter: " + problem, {{"filter", problem}}).with_reason("INVALID_ARGUMENT");
}

Status parse_run_order(const std::string& order_by, storage::RunQuery* query) {
  const std::string problem = order_problem(order_by, query);
  if (problem.empty()) return Status::Ok();
  return Status::InvalidArgument("order_by: " + problem, {{"order_by", problem}}).with_reason("INVALID_ARGUMENT");
}

}  // namespace fsdyn::server
