#include "server/spec_checks.h"

#include <cmath>
#include <string>
#include <vector>

#include <google/protobuf/descriptor.h>

namespace fsdyn::server {

namespace {
using google::protobuf::FieldDescriptor;

void walk(const google::protobuf::Message& m, const std::string& path, size_t max_string_bytes, FieldViolations& out) {
  const auto* refl = m.GetReflection();
  std::vector<const FieldDescriptor*> fields;
  refl->ListFields(m, &fields);
  for (const FieldDescriptor* f : fields) {
    const std::string base = path.empty() ? f->name() : path + "." + f->name();
    const bool repeated = f->is_repeated();
    const int n = repeated ? refl->FieldSize(m, f) : 1;
    for (int i = 0; i < n; ++i) {
      const std::string p = repeated ? base + "[" + std::to_string(i) + "]" : base;
      switch (f->cpp_type()) {
        case FieldDescriptor::CPPTYPE_DOUBLE: {
          const double v = repeated ? refl->GetRepeatedDouble(m, f, i) : refl->GetDouble(m, f);
          if (!std::isfinite(v)) out.add(p, "must be a finite number");
          break;
        }
        case FieldDescriptor::CPPTYPE_FLOAT: {
          const float v = repeated ? refl->GetRepeatedFloat(m, f, i) : refl->GetFloat(m, f);
          if (!std::isfinite(v)) out.add(p, "must be a finite number");
          break;
        }
        case FieldDescriptor::CPPTYPE_STRING: {
          if (max_string_bytes == 0) break;
          std::string scratch;
          const std::string& v = repeated ? refl->GetRepeatedStringReference(m, f, i, &scratch)
                                          : refl->GetStringReference(m, f, &scratch);
          if (v.size() > max_string_bytes)
            out.add(p, "must be at most " + std::to_string(max_string_bytes) + " bytes, got " + std::to_string(v.size()));
          break;
        }
        case FieldDescriptor::CPPTYPE_MESSAGE:
          if (f->is_map()) break;
          walk(repeated ? refl->GetRepeatedMessage(m, f, i) : refl->GetMessage(m, f), p, max_string_bytes, out);
          break;
        default:
          break;
      }
    }
  }
}
}  // namespace

void check_all_numbers_finite(const google::protobuf::Message& message, FieldViolations& out) { walk(message, "", 0, out); }

void check_spec_fields(const google::protobuf::Message& message, size_t max_string_bytes, FieldViolations& out) {
  walk(message, "", max_string_bytes, out);
}

}  // namespace fsdyn::server
