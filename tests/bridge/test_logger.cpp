#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iterator>
#include <fstream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "BridgeTestUtil.h"
#include "bridge/CurrentLogger.h"

using namespace amos;
using namespace amos::bridge;

namespace {

std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream ss(s);
  for (std::string f; std::getline(ss, f, ',');) v.push_back(f);
  return v;
}

}  // namespace

TEST(CurrentLogger, HeaderRecordsAndReadback) {
  const SerialConfig& cfg = test::defaultConfig();
  const std::string path = ::testing::TempDir() + "bridge_logger_a.csv";
  MotorFrame m;
  for (int i = 0; i < kMotors; ++i) m.cmd[i] = -0.5 + 0.05 * i;
  RawSensors raw;
  for (int ch = 0; ch < kChannels; ++ch) raw[ch] = static_cast<std::uint8_t>(ch * 3);
  raw[cfg.current.channel - 1] = 150;
  {
    CurrentLogger log(path, cfg);
    for (int k = 0; k < 5; ++k) log.log(0.1 * k, k + 1, k != 2, m, raw);
  }  // destructor finishes
  const auto l = lines(path);
  ASSERT_EQ(l.size(), 6u);
  const auto h = split(l[0]);
  ASSERT_EQ(h.size(), 6u + kMotors + kChannels);
  EXPECT_EQ(h[0], "t_s");
  EXPECT_EQ(h[3], "current_raw");
  EXPECT_EQ(h[4], "current_a");
  EXPECT_EQ(h[5], "power_w");
  EXPECT_EQ(h[6], "cmd_TR0");
  EXPECT_EQ(h[6 + 18], "cmd_BJ");
  EXPECT_EQ(h[6 + kMotors], "ch01_us_right_adc");
  EXPECT_EQ(h[6 + kMotors + 28], "ch29_current_adc");
  EXPECT_EQ(h[6 + kMotors + 2], "ch03_adc");
  const auto r = split(l[3]);
  ASSERT_EQ(r.size(), h.size());
  EXPECT_NEAR(std::stod(r[0]), 0.2, 1e-9);
  EXPECT_EQ(r[1], "3");
  EXPECT_EQ(r[2], "0");  // not fresh
  EXPECT_EQ(r[3], "150");
  const double i = (150 * 5.0 / 256.0 - 2.5) / 0.037;
  EXPECT_NEAR(std::stod(r[4]), i, 1e-3);
  EXPECT_NEAR(std::stod(r[5]), 5.0 * i, 1e-3);
  for (int k = 0; k < kMotors; ++k) EXPECT_NEAR(std::stod(r[6 + k]), m.cmd[k], 1e-5);
  for (int ch = 0; ch < kChannels; ++ch) EXPECT_EQ(std::stoi(r[6 + kMotors + ch]), raw[ch]);

  // Summary: constant current over 0.4 s.
  std::ifstream js(path + ".summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_EQ(j["records"].get<int>(), 5);
  EXPECT_EQ(j["fresh_records"].get<int>(), 4);
  EXPECT_NEAR(j["duration_s"].get<double>(), 0.4, 1e-9);
  EXPECT_NEAR(j["mean_current_a"].get<double>(), i, 1e-9);
  EXPECT_NEAR(j["energy_ws"].get<double>(), 5.0 * i * 0.4, 1e-9);
}

TEST(CurrentLogger, FlushesAtLeastEverySecond) {
  const SerialConfig& cfg = test::defaultConfig();
  const std::string path = ::testing::TempDir() + "bridge_logger_b.csv";
  CurrentLogger log(path, cfg, 1.0);
  MotorFrame m;
  RawSensors raw{};
  raw[cfg.current.channel - 1] = 128;
  // 27 Hz for 3.5 s of record time; the file is read while the logger is still open.
  int written = 0;
  double t = 0;
  for (; t < 3.5; t += 1.0 / 27.0) {
    log.log(t, ++written, true, m, raw);
    const auto l = lines(path);
    ASSERT_GE(l.size(), 2u) << "first record must be on disk at once";
    // What is on disk is never older than one second behind the newest record.
    const double last_on_disk = std::stod(split(l.back())[0]);
    EXPECT_LE(t - last_on_disk, 1.0 + 2e-6) << "at t = " << t;
  }
  EXPECT_GE(log.flushes(), 4u);
  EXPECT_LE(log.flushes(), 6u);  // batched, not per record
  const CurrentSummary s = log.finish();
  EXPECT_EQ(s.records, static_cast<std::uint64_t>(written));
  EXPECT_NEAR(s.mean_current_a, 0.0, 1e-12);
  EXPECT_EQ(lines(path).size(), static_cast<size_t>(written) + 1);
  EXPECT_THROW(log.log(t, 0, true, m, raw), std::runtime_error);
}

TEST(CurrentLogger, UnwritablePathThrows) {
  EXPECT_THROW(CurrentLogger("/nonexistent-dir/x.csv", test::defaultConfig()), std::runtime_error);
}

// Issue 33, class 3: a device that refuses every byte; no summary file beside it.
TEST(CurrentLogger, ADeviceThatRefusesWritesIsNamedAndGetsNoSiblingFile) {
  try {
    CurrentLogger log("/dev/full", test::defaultConfig());
    ADD_FAILURE() << "the header's write did not fail";
  } catch (const LogWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full: cannot write the header: No space left on device; nothing was written to it"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::ifstream("/dev/full.summary.json").good());
  // /dev/null takes everything: a log, but no summary beside it.
  CurrentLogger null("/dev/null", test::defaultConfig());
  MotorFrame m;
  RawSensors raw{};
  null.log(0, 1, true, m, raw);
  null.finish();
  EXPECT_FALSE(null.regularFile());
  EXPECT_EQ(null.summaryPath(), "");
  EXPECT_NE(null.summaryError().find("not a regular file"), std::string::npos);
  EXPECT_FALSE(std::ifstream("/dev/null.summary.json").good());
}

// Issue 33, class 3: under a file-size limit (in a child, SIGXFSZ ignored as amos's main does)
// the record cut by the failure is removed, and the error, summary() and the summary file
// all give the records the file holds.
TEST(CurrentLogger, AFailedWriteLeavesWholeRecordsAndSaysHowMany) {
  const std::string path = ::testing::TempDir() + "bridge_logger_fsize.csv";
  std::remove((path + ".summary.json").c_str());
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    struct rlimit rl {20000, 20000};
    ::setrlimit(RLIMIT_FSIZE, &rl);
    int code = 3;
    try {
      CurrentLogger log(path, test::defaultConfig(), 0.2);
      MotorFrame m;
      RawSensors raw{};
      raw[test::defaultConfig().current.channel - 1] = 140;
      for (int k = 0; k < 10000; ++k) log.log(0.037 * k, k + 1, true, m, raw);
    } catch (const LogWriteError& e) {
      const std::string w = e.what();
      code = w.find("cannot write a record: File too large; it holds the header and the first ") != std::string::npos ? 0 : 4;
    } catch (...) {
      code = 5;
    }
    ::_exit(code);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0) << "3: no failure, 4: wrong message, 5: another exception";
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(text.empty());
  EXPECT_LE(text.size(), 20000u);
  EXPECT_EQ(text.back(), '\n');
  const auto l = lines(path);
  const std::size_t cols = split(l[0]).size();
  for (const std::string& r : l) EXPECT_EQ(split(r).size(), cols);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(path + ".summary.json"));
  EXPECT_EQ(j["records"].get<std::size_t>(), l.size() - 1);
  EXPECT_NE(j["write_error"].get<std::string>().find("the first " + std::to_string(l.size() - 1) + " records, each whole"),
            std::string::npos)
      << j["write_error"];
  EXPECT_NEAR(j["duration_s"].get<double>(), 0.037 * (l.size() - 2), 1e-6);
}

// Issue 33, class 14: before the first valid answer the raw channels are the link's zeros
// (count 0 reads as -67.6 A); they are not a measurement. No valid answer at all: the
// current figures are null, not -67.6 A and -663 W·s.
TEST(CurrentLogger, RecordsBeforeTheFirstValidAnswerAreNotAMeasurement) {
  const SerialConfig& cfg = test::defaultConfig();
  MotorFrame m;
  RawSensors zero{}, raw{};
  raw[cfg.current.channel - 1] = 150;
  const double i = (150 * 5.0 / 256.0 - 2.5) / 0.037;
  {
    const std::string path = ::testing::TempDir() + "bridge_logger_nothing.csv";
    CurrentLogger log(path, cfg);
    for (int k = 0; k < 10; ++k) log.log(0.1 * k, k + 1, false, m, zero);
    const CurrentSummary s = log.finish();
    EXPECT_EQ(s.records, 10u);
    EXPECT_EQ(s.measured_records, 0u);
    std::ifstream js(path + ".summary.json");
    const nlohmann::json j = nlohmann::json::parse(js);
    EXPECT_EQ(j["records"].get<int>(), 10);
    EXPECT_EQ(j["measured_records"].get<int>(), 0);
    for (const char* k : {"energy_ws", "charge_as", "mean_current_a", "mean_power_w", "peak_current_a"})
      EXPECT_TRUE(j[k].is_null()) << k << " = " << j[k];
    EXPECT_EQ(lines(path).size(), 11u);  // the records are still logged as they came
  }
  {
    const std::string path = ::testing::TempDir() + "bridge_logger_late.csv";
    CurrentLogger log(path, cfg);
    for (int k = 0; k < 3; ++k) log.log(0.1 * k, k + 1, false, m, zero);     // no answer yet
    for (int k = 3; k < 8; ++k) log.log(0.1 * k, k + 1, k != 5, m, raw);      // answers (one kept)
    const CurrentSummary s = log.finish();
    EXPECT_EQ(s.measured_records, 5u);
    EXPECT_NEAR(s.mean_current_a, i, 1e-9);
    EXPECT_NEAR(s.peak_current_a, i, 1e-9);
    EXPECT_NEAR(s.energy_ws, 5.0 * i * 0.4, 1e-9);  // from t = 0.3 to 0.7 only
    EXPECT_NEAR(s.duration_s, 0.7, 1e-9);           // the log's own duration
  }
}
