#include "write_vm.h"

#include <cstdio>
#include <stdexcept>

#include "ink/ink_json.h"
#include "output_files.h"
#if __has_include("vm/pty_server.h")
#include "vm/pty_server.h"
#define PENSCRIPT_WRITE_HAS_VM 1
#endif

namespace app {

#ifdef PENSCRIPT_WRITE_HAS_VM
struct WriteVm::Impl {
  std::unique_ptr<vm::PtyServer> server;
};

void WriteVm::check_faults(const std::string& faults) {
  vm::parse_faults(faults);
}

WriteVm::WriteVm(const machine::Profile& profile, const std::string& faults, double speed)
    : impl_(std::make_unique<Impl>()) {
  vm::VmOptions vo;
  vo.profile = profile;
  vo.faults = vm::parse_faults(faults);
  impl_->server = std::make_unique<vm::PtyServer>(vo, speed);
  path_ = impl_->server->start();
  std::fprintf(stderr, "virtual machine on %s at %gx real time\n", path_.c_str(), speed);
}

void WriteVm::report_to(WriteConsole& console, const std::string& trace_file,
                        const std::string& svg, size_t pages, double page_w_mm, double page_h_mm) {
  vm::PtyServer& server = *impl_->server;
  console.machine_clock_s = [&server] {
    return 1e-6 * server.with_machine([](vm::VirtualMachine& m) { return m.now_us(); });
  };
  // The trace is of one page: saved when it ends, then cleared for the next.
  console.page_drawn = [&server, trace_file, svg, pages, page_w_mm,
                        page_h_mm](const pipeline::PageJob& page) {
    const ink::Ink trace = server.trace();
    server.with_machine([](vm::VirtualMachine& m) { m.clear_trace(); });
    if (!trace_file.empty()) ink::save_json(trace, page_path(trace_file, page.page, pages), false);
    if (!svg.empty()) {
      save_trace_svg(trace, page.intended, page_w_mm, page_h_mm, page_path(svg, page.page, pages));
    }
  };
}

double WriteVm::busy_time_s() {
  return 1e-6 * impl_->server->with_machine([](vm::VirtualMachine& m) {
    const vm::VmStats s = m.stats();
    return s.now_us - s.waited_us;
  });
}

void WriteVm::stop() {
  impl_->server->stop();
}
#else
struct WriteVm::Impl {};

void WriteVm::check_faults(const std::string&) {}

WriteVm::WriteVm(const machine::Profile&, const std::string&, double) {
  throw std::runtime_error("this build has no virtual machine (src/vm)");
}

void WriteVm::report_to(WriteConsole&, const std::string&, const std::string&, size_t, double,
                        double) {}

double WriteVm::busy_time_s() {
  return 0;
}

void WriteVm::stop() {}
#endif

WriteVm::~WriteVm() = default;

}  // namespace app
