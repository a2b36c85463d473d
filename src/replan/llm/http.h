// The one HTTP layer of the client: blocking POSTs over libcurl, safe to call from many threads.
#pragma once

#include <atomic>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace replan {

// One HTTP request. Header values may hold secrets; they are never logged.
struct HttpRequest {
  std::string url;                                           // Full URL.
  std::vector<std::pair<std::string, std::string>> headers;  // Name, value.
  std::string body;                                          // POST body (JSON).
  double connect_timeout_s = 10.0;                           // Time to establish the connection.
  double timeout_s = 120.0;                                  // Time for the whole exchange.
  size_t max_body_bytes = 0;              // Larger answers are abandoned (kTooLarge); 0 = no limit.
  const std::atomic<bool>* stop = nullptr;  // Set (e.g. by Ctrl-C): the exchange is abandoned.
};

// What came back, or why nothing did.
struct HttpResponse {
  // kStopped: the request's stop flag was set; kTooLarge: the answer passed max_body_bytes.
  enum class Transport { kOk, kTimeout, kConnection, kStopped, kTooLarge };
  Transport transport = Transport::kOk;        // kOk when an HTTP status was received.
  std::string transport_error;                 // libcurl's description when not kOk.
  int status = 0;                              // HTTP status code.
  std::map<std::string, std::string> headers;  // Lowercase names; last value wins.
  std::string body;                            // Response body.

  // The value of header `lowercase_name`, or "" when absent.
  std::string Header(const std::string& lowercase_name) const;
};

// Sends `request` as a POST and waits for the answer. Thread-safe; each call has its own
// connection. Loopback addresses are never sent through a proxy. The stop flag is looked at
// every 50 ms whatever the server does (silent, slow or stalled), so a stop ends the exchange
// within a fraction of a second.
HttpResponse HttpPost(const HttpRequest& request);

}  // namespace replan
