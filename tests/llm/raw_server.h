// A loopback TCP server for the misbehaviours an HTTP library will not produce: silence, a reset
// connection, bytes dripped slowly, headers and then nothing, an endless body. Each connection
// runs the test's behaviour in its own thread; everything ends when the server is destroyed.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace replan::testing {

// One accepted connection as a behaviour sees it.
class RawConnection {
 public:
  RawConnection(int fd, const std::atomic<bool>& stopping) : fd_(fd), stopping_(stopping) {}

  // Reads one HTTP request (headers and a Content-Length body); false when the peer left.
  bool ReadRequest() {
    std::string data;
    char buffer[65536];
    size_t body_start = std::string::npos, length = 0;
    for (;;) {
      if (body_start != std::string::npos && data.size() >= body_start + length) return true;
      if (!WaitReadable()) return false;
      const ssize_t n = recv(fd_, buffer, sizeof(buffer), 0);
      if (n <= 0) return false;
      data.append(buffer, static_cast<size_t>(n));
      if (body_start == std::string::npos) {
        const size_t end = data.find("\r\n\r\n");
        if (end == std::string::npos) continue;
        body_start = end + 4;
        std::string head = data.substr(0, end);
        for (char& c : head) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (size_t at = head.find("content-length:"); at != std::string::npos) {
          length = std::stoul(head.substr(at + 15));
        }
      }
    }
  }

  // Sends `bytes`; false when the peer has gone.
  bool Send(const std::string& bytes) {
    size_t sent = 0;
    while (sent < bytes.size()) {
      const ssize_t n = send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) return false;
      sent += static_cast<size_t>(n);
    }
    return true;
  }

  // Waits `seconds` or until the server stops; false when it stopped.
  bool Sleep(double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      if (stopping_) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return !stopping_;
  }

  // Waits until the server stops or the peer closes the connection.
  void Hold() {
    char byte;
    while (!stopping_) {
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, 20) > 0) {
        if (recv(fd_, &byte, 1, MSG_PEEK) <= 0) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    }
  }

  // Closes with a TCP reset instead of an orderly close.
  void Reset() {
    linger l{1, 0};
    setsockopt(fd_, SOL_SOCKET, SO_LINGER, &l, sizeof(l));
    close(fd_);
    fd_ = -1;
  }

  ~RawConnection() {
    if (fd_ >= 0) close(fd_);
  }

 private:
  bool WaitReadable() {
    while (!stopping_) {
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, 20) > 0) return true;
    }
    return false;
  }

  int fd_;
  const std::atomic<bool>& stopping_;
};

class RawServer {
 public:
  using Behaviour = std::function<void(RawConnection&)>;

  // Listens on a free port of 127.0.0.1 and runs `behaviour` for every connection.
  explicit RawServer(Behaviour behaviour) : behaviour_(std::move(behaviour)) {
    listen_fd_ = socket(AF_INET, SOCK_STREAM, 0);
    int one = 1;
    setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = 0;
    if (bind(listen_fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0 ||
        listen(listen_fd_, 16) != 0) {
      throw std::runtime_error("RawServer: cannot listen on 127.0.0.1");
    }
    socklen_t size = sizeof(address);
    getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&address), &size);
    port_ = ntohs(address.sin_port);
    accept_thread_ = std::thread([this] { AcceptLoop(); });
  }

  ~RawServer() {
    stopping_ = true;
    accept_thread_.join();
    close(listen_fd_);
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& t : connections_) t.join();
  }

  // http://127.0.0.1:PORT
  std::string Url() const { return "http://127.0.0.1:" + std::to_string(port_); }
  // Connections accepted so far.
  int Accepted() const { return accepted_; }

 private:
  void AcceptLoop() {
    while (!stopping_) {
      pollfd p{listen_fd_, POLLIN, 0};
      if (poll(&p, 1, 20) <= 0) continue;
      const int fd = accept(listen_fd_, nullptr, nullptr);
      if (fd < 0) continue;
      ++accepted_;
      std::lock_guard<std::mutex> lock(mutex_);
      connections_.emplace_back([this, fd] {
        RawConnection connection(fd, stopping_);
        behaviour_(connection);
      });
    }
  }

  Behaviour behaviour_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  std::atomic<int> accepted_{0};
  std::thread accept_thread_;
  std::mutex mutex_;
  std::vector<std::thread> connections_;
};

}  // namespace replan::testing
