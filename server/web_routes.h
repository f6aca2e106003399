// The web page (issue 19, docs/web.md): GET / answers the page, GET /web/app.js and /web/app.css its bundle,
// all compiled into fsdynd from server/web/dist/ (built by `make web`, committed), so the server needs no
// file or second server at run time. The page holds no data: it reads the HTTP/JSON API with the token the
// user enters, so these routes are public (is_web_asset_path) and every data route keeps its auth.
//
// Answers carry a Content-Security-Policy that allows scripts from this origin only, and an ETag of the
// build so that a browser revalidates cheaply.
// Thread safety: handlers only read constant, compiled-in text.
#pragma once

#include <string_view>

namespace httplib {
class Server;
}

namespace fsdyn::server {

// True for the paths install_web_routes serves: the page needs no token, the API it calls does.
bool is_web_asset_path(std::string_view path);

void install_web_routes(httplib::Server& server);

}  // namespace fsdyn::server
