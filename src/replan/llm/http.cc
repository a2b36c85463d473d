#include "replan/llm/http.h"

#include <curl/curl.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <mutex>

namespace replan {
namespace {

void InitCurlOnce() {
  static std::once_flag once;
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

// What the callbacks of one exchange share.
struct Exchange {
  HttpResponse* response = nullptr;
  size_t max_body_bytes = 0;  // 0: no limit.
  bool too_large = false;     // Set when the answer passed the limit.
};

// Returning less than it was given makes libcurl abandon the transfer (CURLE_WRITE_ERROR).
size_t WriteBody(char* data, size_t size, size_t count, void* user) {
  auto* exchange = static_cast<Exchange*>(user);
  std::string& body = exchange->response->body;
  if (exchange->max_body_bytes > 0 && body.size() + size * count > exchange->max_body_bytes) {
    exchange->too_large = true;
    return 0;
  }
  body.append(data, size * count);
  return size * count;
}

size_t WriteHeader(char* data, size_t size, size_t count, void* user) {
  auto* exchange = static_cast<Exchange*>(user);
  HttpResponse* response = exchange->response;
  std::string line(data, size * count);
  if (line.rfind("HTTP/", 0) == 0) {
    response->headers.clear();  // A new response (after 100-continue or a redirect).
    return size * count;
  }
  size_t colon = line.find(':');
  if (colon == std::string::npos) return size * count;
  std::string name = line.substr(0, colon);
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::string value = line.substr(colon + 1);
  auto not_space = [](unsigned char c) { return !std::isspace(c); };
  value.erase(value.begin(), std::find_if(value.begin(), value.end(), not_space));
  value.erase(std::find_if(value.rbegin(), value.rend(), not_space).base(), value.end());
  response->headers[name] = value;
  // A declared length over the limit is refused before any of the body is read.
  if (name == "content-length" && exchange->max_body_bytes > 0 &&
      std::strtoull(value.c_str(), nullptr, 10) > exchange->max_body_bytes) {
    exchange->too_large = true;
    return 0;
  }
  return size * count;
}

// The user's no-proxy list plus the loopback names, so local servers are reached directly.
std::string NoProxyList() {
  std::string list = "localhost,127.0.0.1,::1";
  for (const char* name : {"NO_PROXY", "no_proxy"}) {
    if (const char* value = std::getenv(name); value != nullptr && *value != '\0') {
      list = std::string(value) + "," + list;
      break;
    }
  }
  return list;
}

}  // namespace

std::string HttpResponse::Header(const std::string& lowercase_name) const {
  auto it = headers.find(lowercase_name);
  return it == headers.end() ? "" : it->second;
}

HttpResponse HttpPost(const HttpRequest& request) {
  InitCurlOnce();
  HttpResponse response;
  CURL* curl = curl_easy_init();
  if (curl == nullptr) {
    response.transport = HttpResponse::Transport::kConnection;
    response.transport_error = "could not create a libcurl handle";
    return response;
  }
  curl_slist* headers = nullptr;
  for (const auto& [name, value] : request.headers) {
    headers = curl_slist_append(headers, (name + ": " + value).c_str());
  }
  headers = curl_slist_append(headers, "Expect:");  // No 100-continue round trip for big images.
  char error_buffer[CURL_ERROR_SIZE] = {0};
  std::string no_proxy = NoProxyList();
  curl_easy_setopt(curl, CURLOPT_URL, request.url.c_str());
  curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
  curl_easy_setopt(curl, CURLOPT_POST, 1L);
  curl_easy_setopt(curl, CURLOPT_POSTFIELDS, request.body.data());
  curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(request.body.size()));
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS,
                   static_cast<long>(std::max(1.0, request.connect_timeout_s * 1000)));
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS,
                   static_cast<long>(std::max(1.0, request.timeout_s * 1000)));
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);  // Required for timeouts in multi-threaded use.
  curl_easy_setopt(curl, CURLOPT_NOPROXY, no_proxy.c_str());
  curl_easy_setopt(curl, CURLOPT_ACCEPT_ENCODING, "");
  Exchange exchange{&response, request.max_body_bytes, false};
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, WriteBody);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &exchange);
  curl_easy_setopt(curl, CURLOPT_HEADERFUNCTION, WriteHeader);
  curl_easy_setopt(curl, CURLOPT_HEADERDATA, &exchange);
  curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, error_buffer);

  // The multi interface with a short poll, so that the stop flag is seen every 50 ms even while
  // the server sends nothing (the easy interface would block until the timeout).
  CURLcode code = CURLE_OK;
  bool stopped = false;
  CURLM* multi = curl_multi_init();
  if (multi == nullptr) {
    code = CURLE_OUT_OF_MEMORY;
  } else {
    curl_multi_add_handle(multi, curl);
    int running = 1;
    while (running > 0) {
      if (request.stop != nullptr && request.stop->load()) {
        stopped = true;
        break;
      }
      if (curl_multi_perform(multi, &running) != CURLM_OK) break;
      if (running > 0) curl_multi_poll(multi, nullptr, 0, 50, nullptr);
    }
    int left = 0;
    while (CURLMsg* message = curl_multi_info_read(multi, &left)) {
      if (message->msg == CURLMSG_DONE) code = message->data.result;
    }
    curl_multi_remove_handle(multi, curl);
    curl_multi_cleanup(multi);
  }
  if (stopped) {
    response.transport = HttpResponse::Transport::kStopped;
    response.transport_error = "stopped by the caller";
    response.status = 0;
  } else if (exchange.too_large) {
    response.transport = HttpResponse::Transport::kTooLarge;
    response.transport_error =
        fmt::format("the answer is larger than the limit of {} bytes", request.max_body_bytes);
    response.body.clear();
  } else if (code == CURLE_OK) {
    long status = 0;
    curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &status);
    response.status = static_cast<int>(status);
  } else {
    response.transport = code == CURLE_OPERATION_TIMEDOUT ? HttpResponse::Transport::kTimeout
                                                          : HttpResponse::Transport::kConnection;
    response.transport_error = error_buffer[0] != '\0' ? error_buffer : curl_easy_strerror(code);
  }
  curl_slist_free_all(headers);
  curl_easy_cleanup(curl);
  return response;
}

}  // namespace replan
