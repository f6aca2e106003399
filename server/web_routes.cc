#include "server/web_routes.h"

#include <httplib.h>

#include <functional>
#include <string>

namespace fsdyn::server {

// Compiled in from server/web/dist/ by server/embed_file.cmake (server/CMakeLists.txt).
std::string_view web_index_html();
std::string_view web_app_js();
std::string_view web_app_css();

namespace {

struct Asset {
  const char* path;
  const char* content_type;
  std::string_view (*content)();
};

constexpr Asset kAssets[] = {
    {"/", "text/html; charset=utf-8", web_index_html},
    {"/index.html", "text/html; charset=utf-8", web_index_html},
    {"/web/app.js", "text/javascript; charset=utf-8", web_app_js},
    {"/web/app.css", "text/css; charset=utf-8", web_app_css},
};

// Scripts and connections to this origin only; styles also inline (uPlot sizes its elements with style
// attributes); images also from blob: URLs (the server's plots, fetched with the token).
constexpr const char* kContentSecurityPolicy =
    "default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' blob: data:; "
    "connect-src 'self'; frame-ancestors 'none'; base-uri 'none'; form-action 'none'";

// A strong ETag of the compiled-in content (the build changes it, nothing else can).
std::string etag_of(std::string_view content) {
  std::string etag(1, '"');
  etag += std::to_string(std::hash<std::string_view>{}(content));
  etag.push_back('"');
  return etag;
}

}  // namespace

bool is_web_asset_path(std::string_view path) {
  for (const auto& a : kAssets)
    if (path == a.path) return true;
  return false;
}

void install_web_routes(httplib::Server& server) {
  for (const auto& a : kAssets) {
    server.Get(a.path, [&a, etag = etag_of(a.content())](const httplib::Request& req, httplib::Response& res) {
      const std::string_view body = a.content();
      res.set_header("Content-Security-Policy", kContentSecurityPolicy);
      res.set_header("X-Content-Type-Options", "nosniff");
      res.set_header("Referrer-Policy", "no-referrer");
      res.set_header("Cache-Control", "no-cache");
      res.set_header("ETag", etag);
      if (req.get_header_value("If-None-Match") == etag) {
        res.status = 304;
        return;
      }
      res.set_content(std::string(body), a.content_type);
    });
  }
}

}  // namespace fsdyn::server
