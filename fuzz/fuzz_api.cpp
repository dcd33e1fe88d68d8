// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness: the web API's request handlers (apps/server/api.hpp) on whatever a client
// can send. Input: 1 byte picks the endpoint, then a Content-Type line, a query-string line and
// the body. Any 5xx, a reply that is not valid JSON where JSON is promised, an exception out
// of a handler, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "server/api.hpp"

namespace {
using smoothsketch::server::Params;

std::string_view take_line(std::string_view& in) {
  const std::size_t nl = in.find('\n');
  const std::string_view line = in.substr(0, nl);
  in.remove_prefix(nl == std::string_view::npos ? in.size() : nl + 1);
  return line;
}

// key=value&key=value, as httplib hands them over (already split; no decoding needed here:
// httplib's decoding yields arbitrary bytes too).
Params parse_query(std::string_view q) {
  Params p;
  while (!q.empty()) {
    std::string_view pair = q.substr(0, q.find('&'));
    q.remove_prefix(std::min(q.size(), pair.size() + 1));
    const std::size_t eq = pair.find('=');
    p.emplace(std::string(pair.substr(0, eq)),
              eq == std::string_view::npos ? std::string() : std::string(pair.substr(eq + 1)));
  }
  return p;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > 65536) return 0;
  std::string_view in(reinterpret_cast<const char*>(data) + 1, size - 1);
  const std::string content_type(take_line(in));
  const Params params = parse_query(take_line(in));
  const std::string body(in);
  // Small, quick runs: the lowest resolution cap and a short time limit.
  smoothsketch::server::ApiLimits limits;
  limits.time_limit_seconds = 2;
  limits.max_resolution = 0.25;
  smoothsketch::server::Reply r;
  switch (data[0] % 3) {
    case 0: r = smoothsketch::server::api_mesh(body, content_type, params, limits); break;
    case 1: r = smoothsketch::server::api_complete(body, content_type, params, limits); break;
    default: r = smoothsketch::server::api_sketch(body, content_type); break;
  }
  if (r.status < 200 || r.status >= 500) __builtin_trap();
  if (r.content_type.rfind("application/json", 0) == 0 && !nlohmann::json::accept(r.body))
    __builtin_trap();
  return 0;
}
