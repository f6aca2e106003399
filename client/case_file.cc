#include "client/case_file.h"

#include <fmt/format.h>
#include <google/protobuf/descriptor.h>
#include <google/protobuf/util/json_util.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fsdyn::client {

namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;
using nlohmann::json;

const FieldDescriptor* find_field(const Descriptor* d, const std::string& key) {
  // The protobuf JSON mapping accepts both the proto name and the lowerCamelCase JSON name.
  if (const auto* f = d->FindFieldByName(key)) return f;
  for (int i = 0; i < d->field_count(); ++i)
    if (d->field(i)->json_name() == key) return d->field(i);
  return nullptr;
}

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

const char* json_type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::discarded: return "invalid";
    default: return "a number";
  }
}

// Checks one (non-repeated) value against a field's type. Mapping rules: protobuf JSON mapping
// (https://protobuf.dev/programming-guides/json/): numbers may also be strings ("NaN", "1e3"), 64-bit
// integers are often strings, enums are names or numbers, null means "default".
void check_fields(const json& j, const Descriptor* d, const std::string& path, std::vector<FieldViolation>& out);

void check_value(const json& v, const FieldDescriptor* f, const std::string& path, std::vector<FieldViolation>& out) {
  if (v.is_null()) return;
  auto wrong = [&](const char* expected) {
    out.push_back({path, fmt::format("must be {}, not {}", expected, json_type_name(v))});
  };
  switch (f->cpp_type()) {
    case FieldDescriptor::CPPTYPE_MESSAGE: {
      const Descriptor* m = f->message_type();
      if (m->file()->package() == "google.protobuf") return;  // well-known types have their own JSON forms
      if (!v.is_object()) return wrong("an object");
      check_fields(v, m, path, out);
      return;
    }
    case FieldDescriptor::CPPTYPE_BOOL:
      if (!v.is_boolean()) wrong("true or false");
      return;
    case FieldDescriptor::CPPTYPE_STRING:
      if (!v.is_string()) wrong("a string");
      return;
    case FieldDescriptor::CPPTYPE_ENUM:
      if (v.is_string()) {
        if (f->enum_type()->FindValueByName(v.get<std::string>()) == nullptr) {
          std::string names;
          for (int i = 0; i < f->enum_type()->value_count(); ++i)
            names += (i ? ", " : "") + f->enum_type()->value(i)->name();
          out.push_back({path, fmt::format("unknown value \"{}\" (one of: {})", v.get<std::string>(), names)});
        }
      } else if (!v.is_number_integer()) {
        wrong("an enum name");
      }
      return;
    default:  // numbers: a JSON number, or a string holding one ("1e3", "NaN", "Infinity", "-Infinity")
      if (v.is_string()) {
        const std::string& text = v.get_ref<const std::string&>();
        if (text == "NaN" || text == "Infinity" || text == "-Infinity") return;
        char* end = nullptr;
        errno = 0;
        (void)std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size())
          out.push_back({path, fmt::format("must be a number, not the string \"{}\"", text)});
      } else if (!v.is_number()) {
        wrong("a number");
      }
      return;
  }
}

void check_fields(const json& j, const Descriptor* d, const std::string& path, std::vector<FieldViolation>& out) {
  for (const auto& [key, value] : j.items()) {
    const FieldDescriptor* f = find_field(d, key);
    const std::string here = join(path, key);
    if (f == nullptr) {
      out.push_back({here, fmt::format("unknown field (not in {})", d->full_name())});
      continue;
    }
    const std::string named = join(path, f->name());
    if (f->is_map()) {
      if (value.is_null()) continue;
      if (!value.is_object()) {
        out.push_back({named, fmt::format("must be an object, not {}", json_type_name(value))});
        continue;
      }
      const FieldDescriptor* vf = f->message_type()->map_value();
      for (const auto& [k, v] : value.items()) check_value(v, vf, named + "." + k, out);
    } else if (f->is_repeated()) {
      if (value.is_null()) continue;
      if (!value.is_array()) {
        out.push_back({named, fmt::format("must be an array, not {}", json_type_name(value))});
        continue;
      }
      for (size_t i = 0; i < value.size(); ++i) check_value(value[i], f, fmt::format("{}[{}]", named, i), out);
    } else {
      check_value(value, f, named, out);
    }
  }
}

}  // namespace

std::vector<FieldViolation> parse_strict_json(std::string_view text, std::string_view origin,
                                              google::protobuf::Message& message) {
  std::vector<FieldViolation> out;
  json j;
  try {
    j = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {  // parse_error, and out_of_range.406 for numbers such as 1e400
    out.push_back({std::string(origin), fmt::format("malformed JSON: {}", e.what())});
    return out;
  }
  if (!j.is_object()) {
    out.push_back({std::string(origin), fmt::format("must be a JSON object ({}), not {}",
                                                    message.GetDescriptor()->full_name(), json_type_name(j))});
    return out;
  }
  check_fields(j, message.GetDescriptor(), "", out);
  if (!out.empty()) return out;
  // The protobuf parser is the final word (integer ranges, number strings, oneof conflicts).
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  const auto status = google::protobuf::util::JsonStringToMessage(std::string(text), &message, options);
  if (!status.ok()) out.push_back({std::string(origin), std::string(status.message())});
  return out;
}

CaseFile load_case_file(const std::string& path) {
  CaseFile c;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    c.violations.push_back({path, "cannot read the file"});
    return c;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  c.violations = parse_strict_json(ss.str(), path, c.spec);
  if (c.ok() && c.spec.kind_case() == fsdyn::v1::RunSpec::KIND_NOT_SET)
    c.violations.push_back({"kind", "exactly one of rig, sweep, flex, slosh, swim must be set"});
  return c;
}

}  // namespace fsdyn::client
