#pragma once
// The IMC link to a vehicle over TCP (DUNE's back seat server, port 6006): POSIX sockets, nothing else, so the
// dispatch logic (dispatch_session.hpp) stays testable without a network.
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace auvplan::cli {

struct ImcEndpoint {
  std::string host;
  std::uint16_t port = 0;
};

// "tcp://HOST:PORT"; model::InputError naming `option` for anything else.
ImcEndpoint parse_imc_endpoint(const std::string& url, const std::string& option);

// The connection could not be made or was lost (the vehicle's side, not bad input).
class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TcpLink {
 public:
  // LinkError with the system's reason (refused, no such host, timed out).
  TcpLink(const ImcEndpoint& endpoint, double connect_timeout_s);
  TcpLink(const TcpLink&) = delete;
  TcpLink& operator=(const TcpLink&) = delete;
  ~TcpLink();

  void send(std::span<const std::uint8_t> bytes);
  // What arrives within timeout_s (empty if nothing did); closed() once the vehicle has closed its side.
  std::vector<std::uint8_t> receive(double timeout_s);
  bool closed() const { return closed_; }

 private:
  int fd_ = -1;
  bool closed_ = false;
  std::string name_;
};

}  // namespace auvplan::cli
