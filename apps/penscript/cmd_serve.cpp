// penscript serve: the local web UI and its JSON API, with the virtual machine attached unless a
// serial port is given.
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "command.h"
#include "server/server.h"

namespace {

int run_serve(const server::ServerOptions& options) {
  // Block SIGINT/SIGTERM in every thread and wait for them in this one, so shutdown runs in
  // ordinary code (lifting the pen, closing the port), not inside a signal handler.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  server::Server srv(options);
  srv.start();
  // The address holds the secret every request must carry (docs/web.md, "Security"); it is new at
  // each start, so only someone who can read this output can drive the machine.
  std::cout << "penscript serve: " << srv.url() << "  ("
            << (options.serial_port.empty() ? "virtual machine" : options.serial_port) << ")"
            << std::endl;
  const std::string& host = options.bind_host;
  if (host != "127.0.0.1" && host != "localhost" && host != "::1") {
    std::cout << "penscript serve: listening on " << host
              << ", beyond this computer: anyone who can see the token above can drive the "
                 "machine, and it travels unencrypted (plain HTTP)"
              << std::endl;
  }
  int sig = 0;
  sigwait(&signals, &sig);
  std::cout << "penscript serve: stopping" << std::endl;
  // Stopping lifts the pen first (Server::stop); should a request handler never return, the
  // process still ends rather than ignore the signal.
  std::thread([] {
    std::this_thread::sleep_for(std::chrono::seconds(10));
    std::cerr << "penscript serve: did not stop within 10 s; exiting" << std::endl;
    std::_Exit(3);
  }).detach();
  srv.stop();
  return 0;
}

app::CommandRegistration registration{
    {"serve",
     "Run the web UI (open the address it prints) with the virtual machine or a serial port",
     [](CLI::App& sub) {
       auto options = std::make_shared<server::ServerOptions>();
       sub.add_option("--host", options->bind_host,
                      "Address to listen on (keep 127.0.0.1 unless you know why)")
           ->capture_default_str();
       sub.add_option("--http-port", options->port, "TCP port (0 picks a free one)")
           ->capture_default_str();
       sub.add_option("--port", options->serial_port,
                      "Serial port of a Pico (default: the virtual machine)");
       sub.add_flag("--vm", "Attach the virtual machine (the default when no --port is given)");
       sub.add_option("--vm-speed", options->vm_speed, "The virtual machine's speed-up")
           ->capture_default_str();
       sub.add_option("--db", options->database, "SQLite file for jobs, settings and samples")
           ->capture_default_str();
       sub.add_option("--web-root", options->web_root,
                      "Folder of the UI's files (default: the shipped web/)");
       sub.add_option("--profile", options->profile_path,
                      "Machine profile (default: profiles/default.json)");
       sub.add_option("--queue", options->queue_url,
                      "The fleet's job queue for the Queue page: sqlite:PATH or "
                      "postgresql://USER@HOST/DB (default: as penscript queue, $PENSCRIPT_QUEUE, "
                      "else sqlite:$XDG_DATA_HOME/penscript/queue.db)");
       return [options] { return run_serve(*options); };
     }}};

}  // namespace
