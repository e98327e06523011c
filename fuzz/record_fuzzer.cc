// libFuzzer target for the seismic record readers: the input, written to a
// file, is read as a PEER AT2 record and as a two-column CSV record, each
// integrated (baseline-corrected) and sampled as a run would; any input
// either reads or gives a std::runtime_error naming the file; any other
// exception, a crash, a sanitizer report or a hang is a finding. Built and
// run by tools/run_fuzzer.sh (clang), not part of the default build.
#include <fdem/scene/time_history.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, const std::size_t size)
{
  static const std::string file =
    "/tmp/fdem_record_fuzz_" + std::to_string(::getpid());
  std::ofstream(file, std::ios::binary)
    .write(reinterpret_cast<const char *>(data), size);
  for (const bool at2 : {true, false})
    try
      {
        const auto h   = at2 ? fdem::TimeHistory::from_at2_file(file) :
                               fdem::TimeHistory::from_csv_file(file);
        double     sum = 0;
        for (unsigned int k = 0; k <= 64; ++k)
          sum += h.value(h.start_time() + k * h.duration() / 64);
        const auto v = h.baseline_corrected_velocity_from_acceleration();
        sum += v.value(v.end_time());
        (void)sum;
      }
    catch (const std::runtime_error &)
      {
      }
  return 0;
}
