// Response compression of the HTTP gateway: gzip, never brotli. cpp-httplib (Debian's 0.11, built with
// CPPHTTPLIB_BROTLI_SUPPORT) compresses a response with brotli whenever the request's Accept-Encoding names
// "br", as every browser's does, at brotli's default quality 11: measured 2.9 s for a 420 KB history JSON
// (identity 0.23 s, gzip 0.42 s; docs/web.md "Speed"). The library has no quality setting, so the gateway
// takes "br" out of Accept-Encoding before it answers; gzip stays for slow links.
#pragma once

namespace httplib {
struct Request;
}

namespace fsdyn::server {

// Call from the pre-routing handler, before any route writes its answer.
void drop_brotli_from_accept_encoding(const httplib::Request& req);

}  // namespace fsdyn::server
