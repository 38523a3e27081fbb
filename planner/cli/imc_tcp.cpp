#include "planner/cli/imc_tcp.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "model/error.hpp"

namespace auvplan::cli {
namespace {

int milliseconds(double s) {
  return static_cast<int>(std::ceil(std::max(0.0, s) * 1000.0));
}

}  // namespace

ImcEndpoint parse_imc_endpoint(const std::string& url, const std::string& option) {
  const std::string prefix = "tcp://";
  const auto bad = [&](const std::string& why) {
    return model::InputError(option + ": \"" + url + "\": " + why + " (expected tcp://HOST:PORT)");
  };
  if (url.rfind(prefix, 0) != 0) throw bad("not a tcp:// address");
  std::string rest = url.substr(prefix.size());
  if (!rest.empty() && rest.back() == '/') rest.pop_back();
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0) throw bad("no host and port");
  const std::string port = rest.substr(colon + 1);
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos ||
      std::stoi(port) < 1 || std::stoi(port) > 65535) {
    throw bad("the port is not a number in 1..65535");
  }
  return {rest.substr(0, colon), static_cast<std::uint16_t>(std::stoi(port))};
}

TcpLink::TcpLink(const ImcEndpoint& endpoint, double connect_timeout_s)
    : name_("tcp://" + endpoint.host + ":" + std::to_string(endpoint.port)) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(endpoint.port);
  if (const int rc = getaddrinfo(endpoint.host.c_str(), port.c_str(), &hints, &found); rc != 0) {
    throw LinkError("cannot connect to " + name_ + ": " + gai_strerror(rc));
  }
  std::string why = "no address";
  for (addrinfo* a = found; a != nullptr && fd_ < 0; a = a->ai_next) {
    const int fd = socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, a->ai_protocol);
    if (fd < 0) {
      why = std::strerror(errno);
      continue;
    }
    // A non-blocking connect, so an unreachable host costs the timeout and not the system's minutes.
    int rc = connect(fd, a->ai_addr, a->ai_addrlen);
    if (rc != 0 && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      rc = poll(&p, 1, milliseconds(connect_timeout_s));
      if (rc == 0) {
        why = "timed out after " + std::to_string(connect_timeout_s) + " s";
        rc = -1;
      } else if (rc > 0) {
        int error = 0;
        socklen_t len = sizeof error;
        getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &len);
        rc = error == 0 ? 0 : -1;
        if (error != 0) why = std::strerror(error);
      } else {
        why = std::strerror(errno);
      }
    } else if (rc != 0) {
      why = std::strerror(errno);
    }
    if (rc == 0) {
      fd_ = fd;
    } else {
      close(fd);
    }
  }
  freeaddrinfo(found);
  if (fd_ < 0) throw LinkError("cannot connect to " + name_ + ": " + why);
}

TcpLink::~TcpLink() {
  if (fd_ >= 0) close(fd_);
}

void TcpLink::send(std::span<const std::uint8_t> bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd_, POLLOUT, 0};
      if (poll(&p, 1, 5000) <= 0) throw LinkError("sending to " + name_ + ": timed out");
    } else if (n < 0 && errno != EINTR) {
      throw LinkError("sending to " + name_ + ": " + std::strerror(errno));
    }
  }
}

std::vector<std::uint8_t> TcpLink::receive(double timeout_s) {
  std::vector<std::uint8_t> out;
  if (closed_) return out;
  pollfd p{fd_, POLLIN, 0};
  const int rc = poll(&p, 1, milliseconds(timeout_s));
  if (rc < 0 && errno != EINTR) throw LinkError("receiving from " + name_ + ": " + std::strerror(errno));
  if (rc <= 0) return out;
  std::uint8_t chunk[65536];
  for (;;) {
    const ssize_t n = recv(fd_, chunk, sizeof chunk, 0);
    if (n > 0) {
      out.insert(out.end(), chunk, chunk + n);
      if (out.size() >= (1u << 20)) break;  // enough for one step; the rest next time
      continue;
    }
    if (n == 0) {
      closed_ = true;
    } else if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
      if (errno == ECONNRESET) {
        closed_ = true;
      } else {
        throw LinkError("receiving from " + name_ + ": " + std::strerror(errno));
      }
    }
    break;
  }
  return out;
}

}  // namespace auvplan::cli
