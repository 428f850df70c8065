// libFuzzer target: the spec reader on arbitrary file contents.
//
// The fuzz bytes are the text of a spec file (as read_source would return
// it). A UserError is the expected outcome for bad input; its diagnostic
// must still be one line in the project's format with a real position.
// Any other exception, a crash, a leak, undefined behaviour or a hang is a
// finding (libFuzzer reports uncaught exceptions as deadly signals).
#include <cstddef>
#include <cstdint>
#include <string>

#include "diagnostic.hpp"
#include "idapbc/spec/spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = "fuzz.yaml";
  idapbc::spec::SourceText source{file, std::string(reinterpret_cast<const char*>(data), size)};
  try {
    idapbc::spec::Spec spec = idapbc::spec::read_spec(source);
    (void)spec;
  } catch (const idapbc::UserError& e) {
    idapbc::fuzz::check_diagnostic(e, file, 1);
  }
  return 0;
}
