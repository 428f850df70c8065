// idapbc: the command line. Options -> pipeline -> emitter; exit codes are
// mapped here and nowhere else (listed in the README). No mathematics here.
#include <algorithm>
#include <CLI/CLI.hpp>

#include <link.h>
#include <malloc.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <system_error>
#include <iostream>

#include "batch.hpp"
#include "idapbc/core/errors.hpp"
#include "idapbc/emit/code.hpp"
#include "idapbc/emit/names.hpp"
#include "idapbc/pipeline/pipeline.hpp"

namespace {

using idapbc::ExitCode;
namespace errors = idapbc::errors;

int code(ExitCode c) { return static_cast<int>(c); }

struct Options {
  std::string spec;
  std::string format = "text";
  std::string output;
  bool standalone = false;
  bool no_pdf = false;  // report
  double timeout = 60;
  std::string emit = "controller";  // solve: the last stage to run
  std::string expire_at;             // tests: the stage that starts with its time limit passed
  double memory_mib = 2048;          // address-space limit; 0: none
  // simulate
  double t_end = 300;
  std::string x0, csv, svg;
  bool from_region = false;
};

// "1, 2.5 -3" -> {1, 2.5, -3}; throws UserError on anything else.
std::vector<double> numbers(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::string item;
  auto flush = [&] {
    if (item.empty()) return;
    char* end = nullptr;
    double d = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0' || !std::isfinite(d))
      throw errors::not_a_number(option, item);
    v.push_back(d);
    item.clear();
  };
  for (char ch : text) {
    if (ch == ',' || std::isspace(static_cast<unsigned char>(ch))) flush();
    else item += ch;
  }
  flush();
  return v;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw errors::cannot_write({path, 0, 0, ""}, "the file");
}

int write_output(const Options& o, const std::string& text) {
  if (o.output.empty() || o.output == "-") {
    std::cout << text;
    if (!text.empty() && text.back() != '\n') std::cout << '\n';
    return code(ExitCode::ok);
  }
  std::ofstream out(o.output);
  out << text;
  if (!text.empty() && text.back() != '\n') out << '\n';
  if (!out) {
    std::cerr << errors::cannot_write({o.output, 0, 0, ""}, "the output file").format() << "\n";
    return code(ExitCode::bad_input);
  }
  return code(ExitCode::ok);
}

int run_pdes(const Options& o) {
  const auto source = idapbc::spec::read_source(o.spec);
  const auto result = idapbc::pipeline::run_pdes(source);
  for (const auto& w : result.matching.model.diagnostics.warnings) std::cerr << w.format() << "\n";
  std::string text;
  if (o.format == "json") text = idapbc::emit::pdes_json(result).dump(2);
  else if (o.format == "latex") text = idapbc::emit::pdes_latex(result, o.standalone);
  else text = idapbc::emit::pdes_text(result);
  return write_output(o, text);
}

// The solver stops cooperatively at its deadline, but one GiNaC call cannot
// be interrupted; a watchdog ends the process one second after the limit so
// that no input makes the tool run past it (exit 3, nothing unverified). It is
// a timer signal, not a thread: a process that starts no thread keeps the C
// library's single-threaded paths (malloc without locks), and starts faster.
namespace watchdog {
// What the signal handler writes (set before the timer is armed; write and _exit are
// async-signal-safe).
std::string stdout_msg, stderr_msg;
int exit_code = 0;

extern "C" void expired(int) {
  (void)!::write(1, stdout_msg.data(), stdout_msg.size());
  (void)!::write(2, stderr_msg.data(), stderr_msg.size());
  ::_exit(exit_code);
}
}  // namespace watchdog

class Watchdog {
 public:
  Watchdog(double seconds, const Options& o) {
    if (seconds <= 0) return;
    watchdog::stdout_msg = o.format == "json"
                               ? "{\"status\": \"unsolved\", \"reason\": \"time limit reached\", \"timed_out\": true}\n"
                               : "status: unsolved (time limit reached)\n";
    watchdog::stderr_msg = errors::time_limit({o.spec, 0, 0, ""}, seconds).format() + "\n";
    watchdog::exit_code = code(ExitCode::timeout);
    struct sigaction sa {};
    sa.sa_handler = watchdog::expired;
    sigemptyset(&sa.sa_mask);
    if (::sigaction(SIGALRM, &sa, nullptr) != 0) return;
    const double at = seconds + 1.0;
    itimerval t{};
    t.it_value.tv_sec = static_cast<time_t>(at);
    t.it_value.tv_usec = static_cast<suseconds_t>((at - std::floor(at)) * 1e6);
    armed_ = ::setitimer(ITIMER_REAL, &t, nullptr) == 0;
  }
  ~Watchdog() {
    if (!armed_) return;
    itimerval off{};
    ::setitimer(ITIMER_REAL, &off, nullptr);
    ::signal(SIGALRM, SIG_DFL);
  }
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

 private:
  bool armed_ = false;
};

idapbc::Stage expire_stage(const std::string& name) {
  if (name == "kinetic") return idapbc::Stage::kinetic;
  if (name == "solve") return idapbc::Stage::solve;
  if (name == "controller") return idapbc::Stage::controller;
  return idapbc::Stage::none;
}

// Why no controller was chosen (the result has none or none is chosen).
std::string why_no_controller(const idapbc::pipeline::Solved& result) {
  const auto& c = result.controller;
  if (!c) return errors::no_complete_solution(idapbc::emit::name(result.solution.status()));
  return c->equilibrium.reason.empty() ? c->reason : c->equilibrium.reason;
}

int run_solve(const Options& o) {
  if (o.emit == "pdes" || o.emit == "pfaffian") return run_pdes(o);
  Watchdog watchdog(o.timeout, o);
  const auto source = idapbc::spec::read_source(o.spec);
  const auto result = idapbc::pipeline::run_solve(source, idapbc::Deadline(o.timeout), o.emit == "controller",
                                                  expire_stage(o.expire_at));
  const auto& sol = result.solution;
  for (const auto& w : sol.pfaffian.matching.model.diagnostics.warnings) std::cerr << w.format() << "\n";
  std::string text;
  if (o.format == "c" || o.format == "python" || o.format == "matlab") {
    const auto& c = result.controller;
    if (!c || !c->chosen) {
      std::cerr << errors::no_controller({o.spec, 0, 0, ""}, why_no_controller(result)).format() << "\n";
      return code(ExitCode::not_solved);
    }
    auto lang = o.format == "c" ? idapbc::emit::Language::c
                : o.format == "python" ? idapbc::emit::Language::python
                                       : idapbc::emit::Language::matlab;
    return write_output(o, idapbc::emit::controller_code(sol, *c, lang));
  }
  if (result.controller)
    for (const auto& w : result.controller->warnings) std::cerr << w.format() << "\n";
  if (o.format == "json") text = idapbc::emit::solution_json(sol, result.controller, result.limit).dump(2);
  else if (o.format == "latex") text = idapbc::emit::solution_latex(sol, o.standalone, result.controller);
  else text = idapbc::emit::solution_text(sol, result.controller, result.limit);
  int rc = write_output(o, text);
  if (rc != 0) return rc;
  if (result.limit != idapbc::Stage::none) {
    std::cerr << errors::time_limit_in_stage({o.spec, 0, 0, ""}, o.timeout, idapbc::emit::name(result.limit))
                     .format()
              << "\n";
    return code(ExitCode::timeout);
  }
  return result.complete(o.emit == "controller") ? code(ExitCode::ok) : code(ExitCode::not_solved);
}

// The pipeline up to the controller, the spec's warnings printed (simulate, report).
idapbc::pipeline::Solved solve_with_controller(const Options& o, const idapbc::Deadline& deadline) {
  auto result = idapbc::pipeline::run_solve(idapbc::spec::read_source(o.spec), deadline, true);
  for (const auto& w : result.solution.pfaffian.matching.model.diagnostics.warnings) std::cerr << w.format() << "\n";
  return result;
}

int run_simulate(const Options& o) {
  Watchdog watchdog(o.timeout, o);
  idapbc::Deadline deadline(o.timeout);
  const auto result = solve_with_controller(o, deadline);
  const auto& sol = result.solution;
  if (result.limit != idapbc::Stage::none) {
    std::cerr << errors::time_limit_before_simulation({o.spec, 0, 0, ""}, o.timeout,
                                                      idapbc::emit::name(result.limit))
                     .format()
              << "\n";
    return code(ExitCode::timeout);
  }
  const auto& c = result.controller;
  if (!c || !c->chosen) {
    std::cerr << errors::nothing_to_simulate({o.spec, 0, 0, ""}, why_no_controller(result)).format() << "\n";
    return code(ExitCode::not_solved);
  }
  idapbc::simulate::Options so;
  so.t_end = o.t_end;
  so.x0 = numbers(o.x0, "--x0");
  if (!so.x0.empty() && so.x0.size() != c->equilibrium.coordinates.size())
    throw errors::x0_size(c->equilibrium.coordinates.size(), so.x0.size());
  if (!so.x0.empty()) so.start = idapbc::simulate::Start::given;
  if (o.from_region) {
    const auto& r = c->equilibrium.region;
    std::string why = !r ? "none was made" : !r->estimated ? r->reason : "";
    if (why.empty() && !(r->level > 0)) why = "the estimate is empty (c = 0)";
    if (!why.empty()) {
      std::cerr << errors::no_region({o.spec, 0, 0, ""}, why).format() << "\n";
      return code(ExitCode::not_solved);
    }
    so.x0 = r->boundary_point;
    so.start = idapbc::simulate::Start::region_boundary;
  }
  idapbc::simulate::Simulation sim;
  try {
    sim = idapbc::simulate::simulate(sol, *c, so, deadline);
  } catch (const idapbc::Timeout&) {
    std::cerr << errors::time_limit_in_simulation({o.spec, 0, 0, ""}, o.timeout).format() << "\n";
    return code(ExitCode::timeout);
  }
  const std::string name = sol.pfaffian.matching.model.spec.name;
  const std::string csv_path = o.csv.empty() ? name + "_sim.csv" : o.csv;
  const std::string svg_path = o.svg.empty() ? name + "_sim.svg" : o.svg;
  write_file(csv_path, idapbc::simulate::csv(sim));
  write_file(svg_path, idapbc::simulate::svg(sim, name + (sim.start == idapbc::simulate::Start::region_boundary
                                                              ? ": closed loop from the boundary of the region estimate"
                                                          : sim.start == idapbc::simulate::Start::given
                                                              ? ": closed loop from x0"
                                                              : ": closed loop from a perturbation of x*")));
  std::string text;
  if (o.format == "json") {
    auto j = idapbc::emit::solution_json(sol, c);
    j["simulation"] = idapbc::emit::simulation_json(sim);
    j["simulation"]["files"] = {{"csv", csv_path}, {"svg", svg_path}};
    text = j.dump(2);
  } else {
    text = idapbc::emit::simulation_text(sim) + "wrote " + csv_path + " and " + svg_path + "\n";
  }
  int rc = write_output(o, text);
  if (rc != 0) return rc;
  return sim.converged && sim.H_d_decreasing ? code(ExitCode::ok) : code(ExitCode::not_solved);
}

// `idapbc report SPEC`: the whole story in one LaTeX document (emit::report_latex), with the
// simulation's figure when there is a certified controller, and the PDF when pdflatex is on
// the PATH (run in the document's directory).
std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int run_report(const Options& o) {
  Watchdog watchdog(o.timeout, o);
  idapbc::Deadline deadline(o.timeout);
  const auto result = solve_with_controller(o, deadline);
  const auto& sol = result.solution;
  std::optional<idapbc::simulate::Simulation> sim;
  const auto& c = result.controller;
  if (result.limit == idapbc::Stage::none && c && c->chosen) {
    try {
      sim = idapbc::simulate::simulate(sol, *c, idapbc::simulate::Options{}, deadline);
    } catch (const idapbc::Timeout&) {
      std::cerr << errors::time_limit_in_simulation({o.spec, 0, 0, ""}, o.timeout).format() << "\n";
      return code(ExitCode::timeout);
    }
  }
  const std::string name = sol.pfaffian.matching.model.spec.name;
  const std::string path = o.output.empty() || o.output == "-" ? name + "_report.tex" : o.output;
  write_file(path, idapbc::emit::report_latex(sol, c, sim ? &*sim : nullptr));
  std::cout << "wrote " << path << "\n";
  if (!o.no_pdf && std::system("command -v pdflatex > /dev/null 2>&1") == 0) {
    const auto slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
    const std::string file = slash == std::string::npos ? path : path.substr(slash + 1);
    const std::string cmd = "cd " + shell_quoted(dir) + " && pdflatex -interaction=nonstopmode -halt-on-error " +
                            shell_quoted(file) + " > /dev/null 2>&1";
    const std::string pdf = path.substr(0, path.size() - (path.size() > 4 && path.compare(path.size() - 4, 4, ".tex") == 0 ? 4 : 0)) + ".pdf";
    if (std::system(cmd.c_str()) == 0) std::cout << "wrote " << pdf << "\n";
    else std::cerr << errors::cannot_write({path, 0, 0, ""}, "the PDF (pdflatex failed; see the .log next to it)").format() << "\n";
  }
  if (result.limit != idapbc::Stage::none) return code(ExitCode::timeout);
  return result.complete(true) ? code(ExitCode::ok) : code(ExitCode::not_solved);
}

// The address space is capped so that no input can exhaust the machine: an
// allocation beyond it fails (std::bad_alloc, reported as error[memory]).
// Not under AddressSanitizer, which reserves terabytes of address space.
#if defined(__SANITIZE_ADDRESS__)
#define IDAPBC_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define IDAPBC_ASAN 1
#endif
#endif
// The heap on transparent huge pages. A page fault costs about 16 us on a virtual machine with
// shadow page tables, and a run touches hundreds of heap pages (a small PDE 100, a mechanical
// spec with its controller 250). Before any constructor runs (.preinit_array), the break is put
// on a huge page's boundary and the main arena grown from there by 32 MiB (address space, not
// memory: a page costs only when touched), never trimmed, with blocks up to 16 MiB taken from
// it; that range is marked MADV_HUGEPAGE, so that one fault maps 2 MiB. The kernel falls back
// to small pages when it has no huge one; nothing else changes. Not under AddressSanitizer,
// whose allocator is its own.
#ifndef IDAPBC_ASAN
constexpr std::size_t kHeapReserve = std::size_t{32} << 20;

// The program's own pages mapped in one call each, before any constructor runs: the code
// (about 1,800 pages, read-only, from the page cache), the writable data past the RELRO part,
// and the top 96 KiB of the stack. Fault by fault, a small PDE took about 100 faults in the code
// (each mapping up to 16 pages around it), 20 in the data and 20 on the stack; populated, they
// cost a fraction of that (about 0.3 ms less of its 4.5 ms). A range the kernel cannot populate
// (MADV_POPULATE_* is Linux 5.14 on) is left to fault as before.
#ifndef MADV_POPULATE_READ
#define MADV_POPULATE_READ 22
#define MADV_POPULATE_WRITE 23
#endif
void populate_image() {
  // The executable is the first object dl_iterate_phdr reports; dlpi_addr is its load bias
  // (0 when it is linked non-PIE, as the static CLI is).
  (void)::dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) {
        constexpr std::uintptr_t kPage = 4096;
        const auto page_down = [](std::uintptr_t a) { return a & ~(kPage - 1); };
        const auto page_up = [](std::uintptr_t a) { return (a + kPage - 1) & ~(kPage - 1); };
        const auto populate = [](std::uintptr_t from, std::uintptr_t to, int how) {
          if (to > from) (void)::madvise(reinterpret_cast<void*>(from), to - from, how);
        };
        const std::uintptr_t bias = info->dlpi_addr;
        std::uintptr_t relro_end = 0;  // read-only once relocated: not written
        for (int i = 0; i < info->dlpi_phnum; ++i) {
          const auto& ph = info->dlpi_phdr[i];
          if (ph.p_type == PT_GNU_RELRO) relro_end = page_up(bias + ph.p_vaddr + ph.p_memsz);
        }
        for (int i = 0; i < info->dlpi_phnum; ++i) {
          const auto& ph = info->dlpi_phdr[i];
          if (ph.p_type != PT_LOAD) continue;
          const std::uintptr_t from = page_down(bias + ph.p_vaddr), to = page_up(bias + ph.p_vaddr + ph.p_memsz);
          if (ph.p_flags & PF_W) populate(std::max(from, std::min(relro_end, to)), to, MADV_POPULATE_WRITE);
          else if (ph.p_flags & PF_X) populate(from, to, MADV_POPULATE_READ);
        }
        return 1;  // the executable only
      },
      nullptr);
  char here = 0;
  const std::uintptr_t top = reinterpret_cast<std::uintptr_t>(&here) & ~std::uintptr_t{4095};
  (void)::madvise(reinterpret_cast<void*>(top - (std::uintptr_t{96} << 10)), std::size_t{96} << 10,
                  MADV_POPULATE_WRITE);
}

void huge_page_heap(int, char**, char**) {
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  populate_image();
  // One arena for every thread (the region's sampling has one): a second arena would reserve
  // 64 MiB of address space, and under a small --memory-limit the C library then tries that
  // again, and fails, at every allocation of the thread (an mmap each, 16 times slower).
  ::mallopt(M_ARENA_MAX, 1);
  // What is left of the arena's first top (on small pages, mostly untouched) is held too, or the
  // first blocks would come from it.
  static void* held[2] = {nullptr, nullptr};  // for good (reachable, never freed)
  const std::size_t left = ::mallinfo2().keepcost;
  if (left > 256 && !(held[0] = std::malloc(left - 128))) return;
  const auto at = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  const auto lo = (at + kHuge - 1) & ~(kHuge - 1);
  if (lo > at && ::sbrk(static_cast<std::intptr_t>(lo - at)) == reinterpret_cast<void*>(-1)) return;
  if (::mallopt(M_TOP_PAD, static_cast<int>(kHeapReserve)) == 0 || ::mallopt(M_TRIM_THRESHOLD, 1 << 30) == 0 ||
      ::mallopt(M_MMAP_THRESHOLD, 16 << 20) == 0)
    return;
  // A block of almost a huge page, more than the arena's top holds (the C library's start-up
  // made it): the arena grows from the break (lo) by it and the reserve. It is held for good,
  // untouched but for its header: what follows it, from the next boundary, is touched first after
  // the advice (a huge page is only mapped where no small one is yet).
  if (!(held[1] = std::malloc(kHuge - 4096))) return;
  const auto from = (reinterpret_cast<std::uintptr_t>(held[1]) + 2 * kHuge - 4096 - 1) & ~(kHuge - 1);
  const auto hi = reinterpret_cast<std::uintptr_t>(::sbrk(0)) & ~(kHuge - 1);
  if (hi > from) (void)::madvise(reinterpret_cast<void*>(from), hi - from, MADV_HUGEPAGE);
}
__attribute__((section(".preinit_array"), used)) void (*const huge_page_heap_at_start)(int, char**, char**) =
    huge_page_heap;
#endif

void limit_memory(double mib) {
#ifndef IDAPBC_ASAN
  if (mib <= 0) return;
  rlimit r{};
  r.rlim_cur = r.rlim_max = static_cast<rlim_t>(mib * 1024 * 1024);
  // Under a small limit the heap's reserve (huge_page_heap) is given back first: the limit is
  // on what the run takes, not on that.
  if (r.rlim_cur < 16 * kHeapReserve) {
    ::mallopt(M_TOP_PAD, 0);
    ::malloc_trim(0);
  }
  ::setrlimit(RLIMIT_AS, &r);
#else
  (void)mib;
#endif
}

int memory_exhausted(const Options& o) {
  std::cerr << errors::memory_limit({o.spec, 0, 0, ""}, o.memory_mib).format() << "\n";
  return code(ExitCode::timeout);
}

void common_options(CLI::App* cmd, Options& o, const std::vector<std::string>& formats) {
  cmd->add_option("spec", o.spec, "Spec file (YAML or JSON); '-' reads standard input")->required();
  cmd->add_option("--format", o.format, "Output format")
      ->check(CLI::IsMember(formats));
  cmd->add_option("-o,--output", o.output, "Write the output to FILE instead of standard output");
  if (std::find(formats.begin(), formats.end(), "latex") != formats.end())
    cmd->add_flag("--standalone", o.standalone, "LaTeX: a complete document for pdflatex");
  cmd->add_option("--memory-limit", o.memory_mib, "Address-space limit in MiB (default 2048; 0: none)")
      ->check(CLI::NonNegativeNumber);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"idapbc: solves the matching equations of IDA-PBC symbolically"};
  app.set_version_flag("--version", std::string("idapbc ") + IDAPBC_VERSION);
  app.require_subcommand(1);
  Options o;
  CLI::App* pdes = app.add_subcommand(
      "pdes", "Derive the matching PDEs and their Pfaffian (characteristic) systems");
  common_options(pdes, o, {"text", "json", "latex"});
  CLI::App* solve = app.add_subcommand(
      "solve", "Solve the matching PDEs: invariants, particular solution, verified");
  common_options(solve, o, {"text", "json", "latex", "c", "python", "matlab"});
  solve->add_option("--timeout", o.timeout, "Stop after SECONDS and report what was found (exit 3)")
      ->check(CLI::NonNegativeNumber);
  solve->add_option("--emit", o.emit, "Stop after this stage: pdes, pfaffian, solution, controller")
      ->check(CLI::IsMember({"pdes", "pfaffian", "solution", "controller"}));
  // For the tests of the time limit in each stage; not in --help.
  solve->add_option("--expire-at", o.expire_at, "Start this stage with its time limit passed")
      ->check(CLI::IsMember({"kinetic", "solve", "controller"}))
      ->group("");

  CLI::App* sim = app.add_subcommand(
      "simulate", "Integrate the closed loop from a perturbation of x*; CSV, SVG and a summary");
  common_options(sim, o, {"text", "json"});
  sim->add_option("--t-end", o.t_end, "Final time (default 300)")->check(CLI::PositiveNumber);
  auto* x0 = sim->add_option("--x0", o.x0, "Initial state, comma-separated (default: x* perturbed)");
  sim->add_flag("--from-region", o.from_region,
                "Start on the boundary of the region-of-attraction estimate (equilibrium.region)")
      ->excludes(x0);
  sim->add_option("--csv", o.csv, "Trajectory file (default NAME_sim.csv)");
  sim->add_option("--svg", o.svg, "Plot of the states and H_d (default NAME_sim.svg)");
  sim->add_option("--timeout", o.timeout, "Stop after SECONDS (exit 3)")->check(CLI::NonNegativeNumber);

  CLI::App* report = app.add_subcommand(
      "report", "One LaTeX document (and its PDF when pdflatex is there): model, PDEs, solution, controller, "
                "certificate, simulation");
  report->add_option("spec", o.spec, "Spec file (YAML or JSON); '-' reads standard input")->required();
  report->add_option("-o,--output", o.output, "The document (default NAME_report.tex)");
  report->add_flag("--no-pdf", o.no_pdf, "Do not run pdflatex");
  report->add_option("--timeout", o.timeout, "Stop after SECONDS (exit 3)")->check(CLI::NonNegativeNumber);
  report->add_option("--memory-limit", o.memory_mib, "Address-space limit in MiB (default 2048; 0: none)")
      ->check(CLI::NonNegativeNumber);

  idapbc::cli::BatchOptions bo;
  CLI::App* batch = app.add_subcommand(
      "batch", "Solve many specs, each in its own process: progress, summary table, JUnit XML");
  batch->add_option("inputs", bo.inputs, "Directories (searched recursively) and spec files")->required();
  batch->add_option("-j,--jobs", bo.jobs, "Specs solved at once (default: one per core)");
  batch->add_option("--timeout", bo.timeout, "Per spec, in seconds (default 60)")->check(CLI::NonNegativeNumber);
  batch->add_option("--junit", bo.junit, "Write a JUnit XML report to FILE");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << errors::command_line(e.what()).format() << "\n";
    return code(ExitCode::bad_input);
  }

  if (!batch->parsed()) limit_memory(o.memory_mib);
  try {
    if (pdes->parsed()) return run_pdes(o);
    if (solve->parsed()) return run_solve(o);
    if (sim->parsed()) return run_simulate(o);
    if (report->parsed()) return run_report(o);
    if (batch->parsed()) {
      char self[4096];
      ssize_t len = ::readlink("/proc/self/exe", self, sizeof self - 1);
      bo.self = len > 0 ? std::string(self, static_cast<std::size_t>(len)) : std::string(argv[0]);
      return idapbc::cli::run_batch(bo);
    }
  } catch (const idapbc::UserError& e) {
    std::cerr << e.format() << "\n";
    return code(ExitCode::bad_input);
  } catch (const std::bad_alloc&) {
    return memory_exhausted(o);
  } catch (const std::exception& e) {
    auto* se = dynamic_cast<const std::system_error*>(&e);
    if (se && se->code() == std::errc::resource_unavailable_try_again)
      return memory_exhausted(o);  // no memory left for a thread's stack
    std::cerr << errors::internal_error(e.what()) << "\n";
    return code(ExitCode::internal);
  }
  return code(ExitCode::bad_input);
}
