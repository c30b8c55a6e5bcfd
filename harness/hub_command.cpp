// seatfe hub: the tcpq:// hub for LCM across processes, on 127.0.0.1 only (tcpq_hub.hpp).
#include <csignal>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "options.hpp"
#include "tcpq_hub.hpp"

namespace seatfe::cli {

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) { g_stop.store(true); }

}  // namespace

int hub_command(const std::vector<std::string>& args) {
  int port = 7700;
  long max_queue_mb = 512;
  std::string port_file;
  bool quiet = false;
  const auto app =
      make_app("seatfe hub",
               "Relays LCM messages between processes that open tcpq://127.0.0.1:PORT "
               "(seatfe run, solve and replay --lcm, seatfe compare, the dashboard, any "
               "LCM 1.3+ program). Listens on 127.0.0.1 only; nothing outside this "
               "machine can connect. Runs until SIGINT or SIGTERM, then prints what it "
               "relayed.");
  app->add_option("--port", port, "TCP port (0: a free port, printed and written to --port-file)")
      ->check(whole_in(0, 65535))
      ->type_name("N");
  app->add_option("--port-file", port_file,
                  "write the port there once listening (for scripts and tests)")
      ->type_name("FILE");
  app->add_option("--max-queue", max_queue_mb,
                  "a client's unsent bytes at most, MB: one that stops reading is closed there, "
                  "the others are not held up")
      ->check(whole_in(1, 1L << 20))
      ->type_name("MB");
  app->add_flag("--quiet", quiet, "no summary of the connections at the end");
  app->footer("The hub listens on 127.0.0.1 only, by design: it has no --bind or --host.");
  const auto hint = [](const std::string& a) -> std::string {
    return a == "--bind" || a == "--host" ? "the hub listens on 127.0.0.1 only, by design" : "";
  };
  if (const int code = parse(*app, args, hint); code >= 0) return code;
  try {
    TcpqHub hub(port, static_cast<std::size_t>(max_queue_mb) << 20);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::printf("seatfe hub: listening on tcpq://127.0.0.1:%d\n", hub.port());
    std::fflush(stdout);
    if (!port_file.empty()) {  // written whole, then renamed: a reader never sees half of it
      const std::string tmp = port_file + ".tmp";
      std::ofstream(tmp) << hub.port() << "\n";
      if (std::rename(tmp.c_str(), port_file.c_str()) != 0) {
        std::fprintf(stderr, "seatfe hub: output error: cannot write %s\n", port_file.c_str());
        return kOutputError;
      }
    }
    hub.serve(g_stop);
    if (!quiet) std::printf("seatfe hub: %s\n", hub.summary().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kOutputError;
  }
  return kOk;
}

}  // namespace seatfe::cli
