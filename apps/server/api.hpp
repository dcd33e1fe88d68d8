// SPDX-License-Identifier: GPL-3.0-or-later
// The JSON API of `smoothsketch serve`, independent of HTTP: request bytes in, reply out.
// Every failure becomes a JSON error with a 4xx status that names the stroke when it can.
#pragma once
#include <functional>
#include <map>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace smoothsketch::server {

using Params = std::multimap<std::string, std::string>;  // query parameters

struct Reply {
  int status = 200;
  std::string content_type =
      "application/json; charset=utf-8";  // "; charset" keeps httplib from brotli-compressing
  std::string body;
  std::map<std::string, std::string> headers;
  // When set, the reply is NDJSON: `body` is the first line, sent at once, and this computes
  // the second (the fit figures), so the mesh is on screen before they are ready.
  std::function<std::string()> then;
};

struct ApiLimits {
  double time_limit_seconds = 5;  // per request; a request may ask for less, never more
  double max_resolution = 4;      // mesh resolution cap (cost grows with its square)
};

// POST /api/mesh?format=json|glb|obj|ply|stl&resolution=&inflation=&smoothing=&alternative=&orient=
//                &fit=with|after|none&mesh=numbers|base64
// json: {"mesh":{"vertices":[x,y,z,..],"faces":[i,j,k,..]},"report":{..},"overlay":{..}};
// mesh=base64: "mesh":{"encoding":"base64-le","vertices":"..","faces":".."} (float32, uint32).
// fit=after: that line without report.fit, then a line {"fit":{..}} (application/x-ndjson).
// other formats: the encoded file, with the report in the X-Smoothsketch-Report header.
// The body may be a completed drawing ("format": "smoothsketch-completed", drawing units, y up):
// then meshed as given (run_pipeline_completed), refused with the curve and place when it cannot
// be labeled.
// `cancelled` is polled by the pipeline (e.g. a newer request from the same page arrived).
Reply api_mesh(const std::string& body, const std::string& content_type, const Params& params,
               const ApiLimits& limits, std::function<bool()> cancelled = {});

// POST /api/complete: {"overlay":{..},"alternatives":[..],"endpoints":[..]} (drawing frame).
Reply api_complete(const std::string& body, const std::string& content_type, const Params& params,
                   const ApiLimits& limits, std::function<bool()> cancelled = {});

// POST /api/sketch: a JSON or SVG drawing in, the library's canonical sketch JSON out (for
// loading SVG files in the page with the library's own reader).
Reply api_sketch(const std::string& body, const std::string& content_type);

// JSON text of `j`; bytes that are not UTF-8 (quoted from a client's input) become U+FFFD.
std::string json_text(const nlohmann::json& j);

// A JSON error reply: {"error":{"kind","message","what","stroke","point","hint"}}.
Reply error_reply(int status, const std::string& kind, const std::string& message, int stroke = -1,
                  int point = -1, const std::string& what = {}, const std::string& hint = {});

}  // namespace smoothsketch::server
