#pragma once
// The hub of LCM's tcpq:// transport, bound to 127.0.0.1 only (docs/user-guide.md, "seatfe
// hub"). Wire protocol of LCM 1.3 (big-endian 32-bit words): the client opens with
// 0x287617fb and its protocol version, the hub answers 0x287617fa and 0x0100; then the client
// sends PUBLISH (1, channel length, channel, data length, data), SUBSCRIBE (2, length, regular
// expression) and UNSUBSCRIBE (3, length, the same expression); the hub forwards every PUBLISH
// to each client with a subscription that matches the whole channel name, the sender included
// (as LCM's other transports loop back). Nothing is dropped: a slow reader's queue grows up to
// a limit, past which that client is disconnected and counted.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

namespace seatfe::cli {

struct HubStats {
  long clients = 0;           ///< accepted connections
  long refused = 0;           ///< closed for a wrong handshake or a malformed message
  long overflowed = 0;        ///< closed because their queue passed the limit
  long published = 0;         ///< PUBLISH messages received
  long delivered = 0;         ///< copies sent to subscribers
  long subscriptions = 0;     ///< SUBSCRIBE messages
  std::int64_t bytes_in = 0;  ///< payload bytes received
};

class TcpqHub {
 public:
  /// Binds 127.0.0.1:port (0: a free port) and listens. Throws std::runtime_error naming the
  /// port and the system's reason.
  explicit TcpqHub(int port, std::size_t max_queue_bytes = std::size_t(512) << 20);
  ~TcpqHub();
  TcpqHub(const TcpqHub&) = delete;
  TcpqHub& operator=(const TcpqHub&) = delete;

  int port() const;
  /// Serves until `stop` turns true (checked every 100 ms).
  void serve(const std::atomic<bool>& stop);
  HubStats stats() const;
  /// One line: clients, messages, deliveries, refusals.
  std::string summary() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace seatfe::cli
