// The OpenAPI 3 description of the HTTP/JSON API (server/openapi.json, compiled in).
#pragma once

#include <string_view>

namespace fsdyn::server {

std::string_view openapi_document();

}  // namespace fsdyn::server
