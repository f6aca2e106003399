// Structured logs: one JSON object per line on stderr, {"ts": RFC 3339, "level", "event", ...fields}, so that
// journald, Loki or jq can filter them. Thread-safe.
#pragma once

#include <string_view>

#include <nlohmann/json.hpp>

namespace fsdyn::server {

enum class LogLevel { kDebug = 0, kInfo = 1, kWarn = 2, kError = 3 };

void set_log_level(LogLevel level);
bool parse_log_level(std::string_view text, LogLevel* level);
void log_event(LogLevel level, std::string_view event, nlohmann::json fields = nlohmann::json::object());

}  // namespace fsdyn::server
