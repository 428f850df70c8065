// idapbc batch (see batch.hpp).
#include "batch.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "idapbc/core/errors.hpp"
#include "idapbc/emit/names.hpp"

extern char** environ;

namespace idapbc::cli {

namespace {

namespace fs = std::filesystem;

struct Outcome {
  std::string file, name, status;
  int exit_code = -1;
  int invariants = -1;
  std::string verified;  // yes, no, or "-"
  std::string controller = "-";  // assigned, not assigned, or "-" (no equilibrium asked for)
  double seconds = 0;
  bool pass = false;
  std::string failure;   // why not
  std::string stderr_text;
};

bool is_spec(const fs::path& p) {
  const std::string n = p.filename().string();
  auto ends = [&](const std::string& s) { return n.size() >= s.size() && n.compare(n.size() - s.size(), s.size(), s) == 0; };
  return (ends(".yaml") || ends(".yml") || ends(".json")) && !ends(".schema.json");
}

std::vector<std::string> collect(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const auto& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      std::vector<std::string> found;
      for (auto it = fs::recursive_directory_iterator(in, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
        if (it->is_regular_file(ec) && is_spec(it->path())) found.push_back(it->path().string());
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else {
      files.push_back(in);  // a missing file is reported by its own run
    }
  }
  return files;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs `self solve FILE --format json --timeout T`, stdout and stderr to files.
Outcome run_one(const BatchOptions& o, const std::string& file, const fs::path& scratch, int index) {
  Outcome r;
  r.file = file;
  r.name = fs::path(file).stem().string();
  const fs::path out = scratch / fmt::format("{}.out", index), err = scratch / fmt::format("{}.err", index);
  std::vector<std::string> args = {o.self, "solve", file, "--format", "json", "--timeout", fmt::format("{}", o.timeout)};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  int rc = posix_spawn(&pid, o.self.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    r.status = "error";
    r.failure = "cannot start idapbc";
    return r;
  }
  int wstatus = 0;
  while (waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.stderr_text = slurp(err);
  if (WIFSIGNALED(wstatus)) {
    r.status = "crash";
    r.failure = fmt::format("killed by signal {}", WTERMSIG(wstatus));
    return r;
  }
  r.exit_code = WEXITSTATUS(wstatus);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(slurp(out));
  } catch (const nlohmann::json::exception&) {
    r.status = r.exit_code == 2 ? "error" : r.exit_code == 3 ? "timeout" : "no-output";
    std::string first = r.stderr_text.substr(0, r.stderr_text.find('\n'));
    r.failure = first.empty() ? "no JSON result" : first;
    return r;
  }
  r.name = j.value("name", r.name);
  r.status = j.value("status", "unknown");
  if (r.exit_code == 3) r.status = "timeout";
  if (j.contains("solutions") && j["solutions"].is_array()) {
    r.invariants = 0;
    bool all = !j["solutions"].empty();
    for (const auto& s : j["solutions"]) {
      if (s.contains("invariants") && s["invariants"].is_array()) r.invariants += static_cast<int>(s["invariants"].size());
      all = all && s.value("verified", false);
    }
    r.verified = all ? "yes" : "no";
  } else {
    r.verified = "-";
  }
  // The controller's certificate: assigned, not assigned, or none asked for / none built.
  if (j.contains("equilibrium") && j["equilibrium"].is_object() && j["equilibrium"].contains("x"))
    r.controller = j["equilibrium"].value("assignable", false) ? "assigned" : "not assigned";
  // The expectation: the spec's expect block, else "a result, no error".
  if (j.contains("expect") && j["expect"].is_object()) {
    const auto& e = j["expect"];
    std::vector<std::string> why;
    if (e.contains("status") && e["status"] != r.status)
      why.push_back(fmt::format("expected status {}, got {}", e["status"].get<std::string>(), r.status));
    if (e.contains("invariants") && e["invariants"].get<int>() != r.invariants)
      why.push_back(fmt::format("expected {} invariants, got {}", e["invariants"].get<int>(), r.invariants));
    if (e.contains("assignable") && (e["assignable"].get<bool>() ? "assigned" : "not assigned") != r.controller)
      why.push_back(fmt::format("expected the equilibrium {}, got {}",
                                e["assignable"].get<bool>() ? "assigned" : "not assigned", r.controller));
    for (const auto& w : why) r.failure += (r.failure.empty() ? "" : "; ") + w;
  } else if (r.exit_code != 0 && r.exit_code != 1) {
    r.failure = fmt::format("exit status {}", r.exit_code);
  }
  if (r.status == emit::name(Status::solved) && r.verified != "yes") r.failure += (r.failure.empty() ? "" : "; ") + std::string("solved but not verified");
  r.pass = r.failure.empty();
  return r;
}

std::string xml_escape(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') r += ' ';
        else r += c;
    }
  }
  return r;
}

std::string junit(const std::vector<Outcome>& rs, double seconds) {
  std::size_t failures = std::count_if(rs.begin(), rs.end(), [](const Outcome& r) { return !r.pass; });
  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  os << fmt::format("<testsuites tests=\"{}\" failures=\"{}\" time=\"{:.3f}\">\n", rs.size(), failures, seconds);
  os << fmt::format("  <testsuite name=\"idapbc batch\" tests=\"{}\" failures=\"{}\" time=\"{:.3f}\">\n", rs.size(), failures, seconds);
  for (const auto& r : rs) {
    os << fmt::format("    <testcase classname=\"idapbc\" name=\"{}\" file=\"{}\" time=\"{:.3f}\"", xml_escape(r.name),
                      xml_escape(r.file), r.seconds);
    if (r.pass) {
      os << "/>\n";
      continue;
    }
    os << ">\n      <failure message=\"" << xml_escape(r.failure) << "\">" << xml_escape(r.stderr_text)
       << "</failure>\n    </testcase>\n";
  }
  os << "  </testsuite>\n</testsuites>\n";
  return os.str();
}

}  // namespace

int run_batch(const BatchOptions& o) {
  const std::vector<std::string> files = collect(o.inputs);
  if (files.empty()) {
    std::cerr << errors::no_spec_files().format() << "\n";
    return 2;
  }
  std::error_code ec;
  fs::path scratch = fs::temp_directory_path() / fmt::format("idapbc-batch-{}", ::getpid());
  fs::create_directories(scratch, ec);
  const unsigned jobs = std::max(1u, std::min<unsigned>(o.jobs ? o.jobs : std::thread::hardware_concurrency(),
                                                        static_cast<unsigned>(files.size())));
  std::vector<Outcome> results(files.size());
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex mutex;
  auto start = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (std::size_t i; (i = next++) < files.size();) {
      Outcome r = run_one(o, files[i], scratch, static_cast<int>(i));
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      std::cerr << fmt::format("[{}/{}] {:<28} {:<12} {:>6.0f} ms  {}\n", done, files.size(), r.name, r.status,
                               r.seconds * 1000, r.pass ? "ok" : "FAIL: " + r.failure);
      results[i] = std::move(r);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned k = 0; k < jobs; ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  fs::remove_all(scratch, ec);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::size_t failed = 0;
  std::cout << fmt::format("{:<28} {:<12} {:>10} {:>8} {:<12} {:>10}  {}\n", "spec", "status", "invariants",
                           "verified", "controller", "time (ms)", "result");
  for (const auto& r : results) {
    failed += r.pass ? 0 : 1;
    std::cout << fmt::format("{:<28} {:<12} {:>10} {:>8} {:<12} {:>10.0f}  {}\n", r.name, r.status,
                             r.invariants < 0 ? "-" : std::to_string(r.invariants), r.verified, r.controller,
                             r.seconds * 1000, r.pass ? "ok" : "FAIL");
  }
  std::cout << fmt::format("{} specs, {} passed, {} failed, {:.1f} s with {} job{}\n", results.size(),
                           results.size() - failed, failed, seconds, jobs, jobs == 1 ? "" : "s");
  if (!o.junit.empty()) {
    std::ofstream out(o.junit);
    out << junit(results, seconds);
    if (!out) {
      std::cerr << errors::cannot_write({o.junit, 0, 0, ""}, "the JUnit file").format() << "\n";
      return 2;
    }
  }
  return failed ? 1 : 0;
}

}  // namespace idapbc::cli
