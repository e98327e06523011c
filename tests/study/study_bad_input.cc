// Bad input to a study, run serially: a missing record, a sweep over an
// entry that does not exist and a site probe the scene does not have stop the
// study before any run with a message that names them; a member that blows up
// (a base velocity that divides by zero after 0.05 s, which inverts an element)
// is reported in its row while the other member runs to the end; a second run
// of the study skips both finished members; a signal during a member's
// relaxation stops the study with exit code 4 and leaves the members without a
// result, so that a rerun runs them.

#include <fdem/base/checkpoint.h>
#include <fdem/driver/simulation.h>
#include <fdem/study/study.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "study_scene.h"

namespace
{
  std::string
  study(const std::string &name, const std::string &entries)
  {
    return "subsection Study\n  set Name = " + name +
           "\n  set Base scene = small.prm\n  set Output directory = "
           "results\n" +
           entries + "end\n";
  }

  // The message of the InputError the study's set-up throws.
  std::string
  error_of(const std::string &file)
  {
    try
      {
        fdem::study::Study s(file);
      }
    catch (const fdem::InputError &e)
      {
        return e.what();
      }
    return "NO ERROR";
  }

  bool
  contains(const std::string &s, const std::string &what)
  {
    return s.find(what) != std::string::npos;
  }

  std::string
  contents(const std::string &file)
  {
    std::ifstream      in(file);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv, 1);
  fdem_test::Log log;
  std::filesystem::remove_all("results");
  fdem_test::write_small_slide(0.2);

  fdem_test::write_text(
    "missing.prm",
    study("missing",
          "  set Records = no_such_record.AT2\n"
          "  set Record input = Boundary base_bottom/Ground motion x\n"));
  const auto m_missing = error_of("missing.prm");
  std::cout << "missing record: " << m_missing << "\n";
  log.check_true("names the study entry and the file",
                 contains(m_missing, "Study/Records") &&
                   contains(m_missing, "no_such_record.AT2"));

  fdem_test::write_text(
    "misspelt.prm",
    study("misspelt",
          "  set Sweeps = Joint joint/Peak friction angel = 20, 30\n"));
  const auto m_entry = error_of("misspelt.prm");
  std::cout << "sweep over a misspelt entry: " << m_entry << "\n";
  log.check_true("names the member and the entry",
                 contains(m_entry, "member m000") &&
                   contains(m_entry, "Peak friction angel"));

  fdem_test::write_text("no_probe.prm",
                        study("no_probe",
                              "  set Site probe = no_such_probe\n"));
  const auto m_probe = error_of("no_probe.prm");
  std::cout << "site probe not in the scene: " << m_probe << "\n";
  log.check_true("names the probe and the entry",
                 contains(m_probe, "no_such_probe") &&
                   contains(m_probe, "Study/Site probe"));

  fdem_test::write_text(
    "blow.prm",
    study("blow",
          "  set Sweeps = Boundary base_bottom/Velocity y = 0, t < 0.05 ? 0 "
          ": 1/0\n"));
  const int code = fdem::study::run_study("blow.prm", std::cout);
  log.check_true("the study ends normally", code == 0);
  const std::string  table = contents("results/blow/study.csv");
  std::istringstream rows(table);
  std::string        header, m0, m1;
  std::getline(rows, header);
  std::getline(rows, m0);
  std::getline(rows, m1);
  log.check_true("m000 ran to the end", contains(m0, ",ok,"));
  std::cout << "the member that blew up: " << m1 << "\n";
  log.check_true("m001 is reported as stopped by the blow-up check, with "
                 "the check's message",
                 contains(m1, ",failed,") && contains(m1, "at t = 0.05"));

  // Run again: both members have a result and are skipped, so the table
  // is rebuilt from the same rows.
  std::ostringstream second;
  fdem::study::run_study("blow.prm", second);
  log.check_true("a rerun skips the finished members",
                 contains(second.str(), "2 finished before, skipped") &&
                   !contains(second.str(), "started"));
  log.check_true("and gives the same table",
                 contents("results/blow/study.csv") == table);

  // A signal while a member relaxes its initial state stops the study:
  // exit code 4, that member and the ones after it without a result (a
  // rerun runs them), none booked as an error.
  fdem_test::write_text(
    "signal.prm",
    study("signal",
          "  set Sweeps = Joint joint/Peak friction angle = 25, 26\n"
          "  set Overrides = Initial state/Dynamic relaxation = true\n"));
  fdem::request_stop(SIGTERM);
  std::ostringstream interrupted;
  const int code_signal = fdem::study::run_study("signal.prm", interrupted);
  fdem::request_stop(0);
  std::cout << "signal during a member's relaxation:\n" << interrupted.str();
  log.check_true("the study stops with exit code 4", code_signal == 4);
  log.check_true(
    "no member has a result",
    !std::filesystem::exists("results/signal/members/m000/result.csv") &&
      !std::filesystem::exists("results/signal/members/m001/result.csv"));
  std::ostringstream resumed;
  const int code_resumed = fdem::study::run_study("signal.prm", resumed);
  log.check_true("a rerun runs both members to the end",
                 code_resumed == 0 &&
                   contains(resumed.str(), "0 finished before") &&
                   contains(contents("results/signal/study.csv"), "m001,") &&
                   !contains(contents("results/signal/study.csv"), ",error,"));
  return 0;
}
