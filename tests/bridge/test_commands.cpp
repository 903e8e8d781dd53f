// amos emulate / robot / log / validate as subprocesses over a real pty: the unchanged
// controller drives the virtual AMOS II, faults are survived, a disconnect ends the run
// cleanly, validate reproduces the emulator's current. Every wait has a timeout.
#include <gtest/gtest.h>

#include <algorithm>

#include <sys/stat.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>

#include "Subprocess.h"
#include "tests/bridge/PtySkip.h"

using amos::bridge::test::Csv;
using amos::bridge::test::lastLine;
using amos::bridge::test::readCsv;
using amos::bridge::test::readFile;
using amos::bridge::test::Subprocess;

namespace {

const std::string kAmos = AMOS_EXE;
const double kLsb = 5.0 / 256.0 / 0.037;  // one ADC count [A]

class Commands : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = ::testing::TempDir() + "amos_cmd_XXXXXX";
    const char* d = ::mkdtemp(tmpl.data());
    ASSERT_NE(d, nullptr);
    dir_ = d;
  }
  void TearDown() override {
    if (!HasFailure()) std::system(("rm -rf '" + dir_ + "'").c_str());
    else std::cerr << "kept " << dir_ << "\n";
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }

  // Starts amos emulate and returns its device path.
  std::string startEmulator(std::vector<std::string> extra) {
    std::vector<std::string> args = {kAmos, "emulate", "--log", path("truth.csv")};
    args.insert(args.end(), extra.begin(), extra.end());
    emu_ = std::make_unique<Subprocess>(args, "", path("emulate.err"));
    const std::string dev = emu_->readLine(20);
    EXPECT_EQ(dev.rfind("/dev/pts/", 0), 0u) << "emulator printed '" << dev << "': " << readFile(path("emulate.err"));
    return dev;
  }
  int stopEmulator() {
    emu_->signal(SIGTERM);
    return emu_->wait(10);
  }
  // Runs an amos command to completion; stdout to name.out, stderr to name.err.
  int run(const std::string& name, std::vector<std::string> args, double timeout_s = 40) {
    args.insert(args.begin(), kAmos);
    Subprocess p(args, path(name + ".out"), path(name + ".err"));
    return p.wait(timeout_s);
  }
  nlohmann::json jsonOf(const std::string& name) { return nlohmann::json::parse(lastLine(readFile(path(name + ".out")))); }

  std::string dir_;
  std::unique_ptr<Subprocess> emu_;
};

// The robot log's rows by cycle, and the emulator's by request (= host cycle while no host
// byte is lost: one request per cycle).
struct Aligned {
  int compared = 0, fresh = 0, mismatched_raw = 0;
  double max_err_a = 0;
};
Aligned align(const Csv& robot, const Csv& truth) {
  std::map<long, std::size_t> byReq;
  const int rq = truth.col("request");
  for (std::size_t i = 0; i < truth.rows.size(); ++i) byReq[std::stol(truth.rows[i][rq])] = i;
  const int cc = robot.col("cycle"), cf = robot.col("fresh"), cr = robot.col("current_raw"), ca = robot.col("current_a");
  const int ta = truth.col("current_a"), tr = truth.col("current_adc");
  Aligned a;
  for (const auto& row : robot.rows) {
    if (row[cf] != "1") continue;
    ++a.fresh;
    const auto it = byReq.find(std::stol(row[cc]));
    if (it == byReq.end()) continue;
    const auto& t = truth.rows[it->second];
    ++a.compared;
    if (row[cr] != t[tr]) ++a.mismatched_raw;
    a.max_err_a = std::max(a.max_err_a, std::fabs(std::stod(row[ca]) - std::stod(t[ta])));
  }
  return a;
}

double advanced(const Csv& truth) {
  const int cx = truth.col("x_m");
  return std::stod(truth.rows.back()[cx]) - std::stod(truth.rows.front()[cx]);
}

// Every row has the header's field count (a complete, readable CSV).
void expectComplete(const Csv& c) {
  ASSERT_FALSE(c.header.empty());
  for (std::size_t i = 0; i < c.rows.size(); ++i) ASSERT_EQ(c.rows[i].size(), c.header.size()) << "row " << i + 1;
}

TEST_F(Commands, RobotDrivesRealtimeEmulatorWaveGait) {
  AMOS_SKIP_WITHOUT_PTY();
  const std::string dev = startEmulator({});
  ASSERT_FALSE(dev.empty());
  const int rc = run("robot", {"robot", "--port", dev, "--gait", "wave", "--duration", "8", "--log", path("robot.csv"), "--json"});
  ASSERT_EQ(rc, 0) << readFile(path("robot.err"));
  EXPECT_EQ(stopEmulator(), 0) << readFile(path("emulate.err"));
  const nlohmann::json j = jsonOf("robot");
  EXPECT_EQ(j["stop"], "duration");
  EXPECT_EQ(j["link"]["cycles"], 216);  // 8 s at 27 Hz
  EXPECT_EQ(j["safe_posture"], "sent");
  const Csv robot = readCsv(path("robot.csv")), truth = readCsv(path("truth.csv"));
  expectComplete(robot);
  EXPECT_EQ(robot.rows.size(), 216u);  // one record per cycle
  EXPECT_EQ(j["log_summary"]["records"], 216);
  // The virtual robot walked forward in its model.
  EXPECT_GT(advanced(truth), 0.10) << "trunk advanced " << advanced(truth) << " m";
  // The logged current is the emulator's ground truth within the ADC's resolution.
  const Aligned a = align(robot, truth);
  EXPECT_GE(a.fresh, 190) << "too many skipped cycles (a loaded machine can delay a few answers)";
  EXPECT_EQ(a.compared, a.fresh);
  EXPECT_EQ(a.mismatched_raw, 0);
  EXPECT_LE(a.max_err_a, kLsb / 2 + 1e-3);
}

TEST_F(Commands, LockstepEmulatorLogValidatesToZeroErrorAndSeesAChangedParameter) {
  AMOS_SKIP_WITHOUT_PTY();
  const std::string dev = startEmulator({"--pacing", "lockstep"});
  ASSERT_FALSE(dev.empty());
  ASSERT_EQ(run("robot", {"robot", "--port", dev, "--gait", "wave", "--duration", "6", "--log", path("robot.csv"), "--json"}), 0)
      << readFile(path("robot.err"));
  EXPECT_EQ(stopEmulator(), 0);
  const Csv robot = readCsv(path("robot.csv")), truth = readCsv(path("truth.csv"));
  EXPECT_EQ(robot.rows.size(), 162u);
  const Aligned a = align(robot, truth);
  EXPECT_EQ(a.mismatched_raw, 0);
  EXPECT_LE(a.max_err_a, kLsb / 2 + 1e-3);
  EXPECT_GT(advanced(truth), 0.05);

  ASSERT_EQ(run("validate", {"validate", path("robot.csv"), "--out", path("val"), "--json"}), 0) << readFile(path("validate.err"));
  const nlohmann::json v = jsonOf("validate");
  const nlohmann::json& o = v["overall"];
  std::cout << "validate (emulator log): n " << o["n"] << ", bias " << o["bias_a"] << " A, RMSE " << o["rmse_a"]
            << " A, RMSE vs predicted ADC " << o["rmse_quantised_a"] << " A, corr " << o["correlation"] << ", energy "
            << o["energy_diff_pct"] << " %\n";
  EXPECT_GE(o["n"].get<int>(), 155);
  EXPECT_LT(o["rmse_quantised_a"].get<double>(), 1e-9);  // the same counts as the emulator sent
  EXPECT_LE(o["rmse_a"].get<double>(), kLsb / 2);         // quantisation only
  EXPECT_LT(std::fabs(o["bias_a"].get<double>()), 0.1);
  EXPECT_GT(o["correlation"].get<double>(), 0.9);
  EXPECT_LT(std::fabs(o["energy_diff_pct"].get<double>()), 3.0);
  EXPECT_EQ(v["best_lag_cycles"], 1);
  EXPECT_GE(v["phases"].size(), 2u);
  const Csv series = readCsv(path("val/validation.csv"));
  EXPECT_EQ(series.rows.size(), 162u);
  EXPECT_TRUE(nlohmann::json::parse(readFile(path("val/validation.json")))["overall"].is_object());

  // The same log against a model with a changed parameter: 4x the board quiescent current.
  nlohmann::json ep = nlohmann::json::parse(readFile(AMOS_DATA_DIR "/servo_electrical.json"));
  const double iq = ep["board"]["quiescent_current_a"]["value"].get<double>();
  ep["board"]["quiescent_current_a"]["value"] = 4 * iq;
  std::ofstream(path("changed.json")) << ep.dump(2);
  ASSERT_EQ(run("changed", {"validate", path("robot.csv"), "--electrical", path("changed.json"), "--json"}), 0)
      << readFile(path("changed.err"));
  const nlohmann::json c = jsonOf("changed")["overall"];
  std::cout << "validate (I_q x4): bias " << c["bias_a"] << " A, RMSE " << c["rmse_a"] << " A, energy "
            << c["energy_diff_pct"] << " %\n";
  EXPECT_NEAR(c["bias_a"].get<double>(), 19 * 3 * iq, 0.15);
  EXPECT_GT(c["energy_diff_pct"].get<double>(), 5.0);
}

TEST_F(Commands, GarbageBytesAreSurvivedAndNeverMisdecoded) {
  AMOS_SKIP_WITHOUT_PTY();
  const std::string dev = startEmulator({"--pacing", "lockstep", "--inject", "noise=0.3", "--seed", "7"});
  ASSERT_FALSE(dev.empty());
  ASSERT_EQ(run("robot", {"robot", "--port", dev, "--duration", "3", "--log", path("robot.csv"), "--json"}), 0)
      << readFile(path("robot.err"));
  EXPECT_EQ(stopEmulator(), 0);
  const nlohmann::json j = jsonOf("robot");
  const Csv robot = readCsv(path("robot.csv")), truth = readCsv(path("truth.csv"));
  EXPECT_EQ(robot.rows.size(), 81u);
  const auto skipped = j["link"]["skipped"].get<int>();
  EXPECT_GT(skipped, 5);  // about 30 % of the answers carry noise
  EXPECT_EQ(j["link"]["valid"].get<int>() + skipped, 81);
  // Inserted bytes make answers too long; a loaded machine may add a late (incomplete) one.
  EXPECT_GT(j["link"]["skipped_too_long"].get<int>(), 5);
  EXPECT_EQ(j["link"]["skipped_too_long"].get<int>() + j["link"]["skipped_incomplete"].get<int>(), skipped);
  const Aligned a = align(robot, truth);
  EXPECT_EQ(a.fresh, 81 - skipped);
  EXPECT_EQ(a.mismatched_raw, 0);
}

TEST_F(Commands, DroppedBytesAreSurvivedAndNeverMisdecoded) {
  AMOS_SKIP_WITHOUT_PTY();
  const std::string dev = startEmulator({"--pacing", "lockstep", "--drop-bytes", "0.01", "--seed", "3"});
  ASSERT_FALSE(dev.empty());
  ASSERT_EQ(run("robot", {"robot", "--port", dev, "--duration", "3", "--log", path("robot.csv"), "--json"}), 0)
      << readFile(path("robot.err"));
  EXPECT_EQ(stopEmulator(), 0);
  const nlohmann::json j = jsonOf("robot");
  const Csv robot = readCsv(path("robot.csv")), truth = readCsv(path("truth.csv"));
  EXPECT_EQ(robot.rows.size(), 81u);
  const auto skipped = j["link"]["skipped"].get<int>();
  EXPECT_GT(skipped, 5);  // 1 - 0.99^33 = 28 % of the answers lose a byte
  EXPECT_GT(j["link"]["skipped_incomplete"].get<int>(), 5);
  EXPECT_EQ(j["link"]["skipped_too_long"].get<int>() + j["link"]["skipped_incomplete"].get<int>(), skipped);
  EXPECT_EQ(j["link"]["skipped_no_sync"].get<int>() + j["link"]["skipped_implausible"].get<int>(), 0);
  const Aligned a = align(robot, truth);
  EXPECT_EQ(a.fresh, 81 - skipped);
  EXPECT_EQ(a.mismatched_raw, 0);
}

TEST_F(Commands, LateAnswersAreSkippedOrAcceptedAsAnEarlierCyclesIntactAnswer) {
  AMOS_SKIP_WITHOUT_PTY();
  // 50 ms > the 37 ms period: a late answer lands in the next cycle, next to that cycle's own
  // answer (too long: skipped), or alone if that one is late too (accepted: an intact answer
  // to an earlier request, the documented limit of a protocol without sequence numbers). It is
  // usually one period old; a loaded machine can delay it by one more period. What must never
  // happen is a value the emulator did not send for one of the last few requests.
  const std::string dev = startEmulator({"--pacing", "lockstep", "--inject", "delay=50,delay-prob=0.2", "--seed", "5"});
  ASSERT_FALSE(dev.empty());
  ASSERT_EQ(run("robot", {"robot", "--port", dev, "--duration", "3", "--log", path("robot.csv"), "--json"}), 0)
      << readFile(path("robot.err"));
  EXPECT_EQ(stopEmulator(), 0);
  const nlohmann::json j = jsonOf("robot");
  EXPECT_GT(j["link"]["skipped"].get<int>(), 5);
  const Csv robot = readCsv(path("robot.csv")), truth = readCsv(path("truth.csv"));
  EXPECT_EQ(robot.rows.size(), 81u);
  std::map<long, std::string> adc;
  for (const auto& t : truth.rows) adc[std::stol(t[truth.col("request")])] = t[truth.col("current_adc")];
  constexpr int kMaxAge = 4;
  std::array<int, kMaxAge + 1> byAge{};
  int misdecoded = 0;
  for (const auto& r : robot.rows) {
    if (r[robot.col("fresh")] != "1") continue;
    const long k = std::stol(r[robot.col("cycle")]);
    const std::string& raw = r[robot.col("current_raw")];
    int age = 0;
    while (age <= kMaxAge && !(adc.count(k - age) && raw == adc[k - age])) ++age;
    if (age > kMaxAge) ++misdecoded;
    else ++byAge[age];
  }
  EXPECT_EQ(misdecoded, 0) << byAge[0] << " current, " << byAge[1] << " one period old";
  // How many land a period late depends on the machine's load as much as on the injection.
  const int fresh = byAge[0] + byAge[1] + byAge[2] + byAge[3] + byAge[4];
  EXPECT_GT(3 * byAge[0], fresh) << byAge[0] << " of " << fresh << " current";
}

TEST_F(Commands, DisconnectEndsTheRunWithAClearMessageAndACompleteLog) {
  AMOS_SKIP_WITHOUT_PTY();
  const std::string dev = startEmulator({"--disconnect-after", "1.5"});
  ASSERT_FALSE(dev.empty());
  const int rc = run("robot", {"robot", "--port", dev, "--duration", "20", "--log", path("robot.csv"), "--json"});
  EXPECT_EQ(rc, 1);
  EXPECT_EQ(emu_->wait(10), 0) << "the emulator ends when its line is closed";
  const std::string err = readFile(path("robot.err"));
  EXPECT_NE(err.find("disconnected"), std::string::npos) << err;
  EXPECT_NE(err.find("complete"), std::string::npos) << err;
  const nlohmann::json j = jsonOf("robot");
  EXPECT_EQ(j["stop"], "disconnected");
  const Csv robot = readCsv(path("robot.csv"));
  expectComplete(robot);
  EXPECT_EQ(static_cast<long>(robot.rows.size()), j["log_summary"]["records"].get<long>());
  EXPECT_GT(robot.rows.size(), 20u);
  EXPECT_LT(robot.rows.size(), 100u);
  const nlohmann::json s = nlohmann::json::parse(readFile(path("robot.csv.summary.json")));
  EXPECT_EQ(s["records"], j["log_summary"]["records"]);
}

// SIGINT (Ctrl-C) and SIGHUP (the terminal or ssh session lost, issue 33) stop alike; the
// emulator stopped by the same signal exits 0 too.
TEST_F(Commands, CtrlCStopsWithSafePostureAndFinishedLog) {
  AMOS_SKIP_WITHOUT_PTY();
  for (const int sig : {SIGINT, SIGHUP}) {
    SCOPED_TRACE(sig == SIGINT ? "SIGINT" : "SIGHUP");
    const std::string name = sig == SIGINT ? "robot" : "robot_hup";
    const std::string dev = startEmulator({});
    ASSERT_FALSE(dev.empty());
    Subprocess robot({kAmos, "robot", "--port", dev, "--log", path(name + ".csv"), "--json"}, path(name + ".out"),
                     path(name + ".err"));
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    robot.signal(sig);
    ASSERT_EQ(robot.wait(10), 0) << readFile(path(name + ".err"));
    emu_->signal(sig);
    EXPECT_EQ(emu_->wait(10), 0) << readFile(path("emulate.err"));
    const nlohmann::json j = jsonOf(name);
    EXPECT_EQ(j["stop"], "signal");
    EXPECT_EQ(j["safe_posture"], "sent");
    const Csv log = readCsv(path(name + ".csv"));
    expectComplete(log);
    EXPECT_GT(log.rows.size(), 10u);
    EXPECT_EQ(static_cast<long>(log.rows.size()), j["log_summary"]["records"].get<long>());
    EXPECT_TRUE(nlohmann::json::parse(readFile(path(name + ".csv.summary.json")))["energy_ws"].is_number());
  }
}

// Issue 33, class 3: a log write that fails (a file-size limit, as a full disk) stops the run,
// the robot is sent its safe posture first, and what amos reports is what the file holds: whole
// records only (the cut one removed), their number in the message, the --json and the summary.
// A device as the log (/dev/full) gets no summary file beside it.
TEST_F(Commands, FailedLogWriteStopsSafelyAndReportsWhatIsOnDisk) {
  AMOS_SKIP_WITHOUT_PTY();
  const std::string dev = startEmulator({});
  ASSERT_FALSE(dev.empty());
  // ulimit -f counts 512-byte blocks: 40 of them hold about 55 records (2 s at 27 Hz).
  Subprocess limited({"/bin/sh", "-c", "ulimit -f 40 && exec \"$0\" \"$@\"", kAmos, "robot", "--port", dev, "--duration", "10",
                      "--log", path("full.csv"), "--json"},
                     path("full.out"), path("full.err"));
  EXPECT_EQ(limited.wait(40), 1);
  EXPECT_EQ(stopEmulator(), 0);
  const std::string err = readFile(path("full.err"));
  const nlohmann::json j = jsonOf("full");
  EXPECT_EQ(j["stop"], "log-failed");
  EXPECT_EQ(j["safe_posture"], "sent");
  const std::string text = readFile(path("full.csv"));
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "a cut record was left";
  const Csv log = readCsv(path("full.csv"));
  expectComplete(log);
  const long n = static_cast<long>(log.rows.size());
  EXPECT_GT(n, 5);
  EXPECT_LT(n, j["link"]["cycles"].get<long>());
  EXPECT_EQ(j["log_summary"]["records"].get<long>(), n);
  EXPECT_NE(err.find(path("full.csv") + ": cannot write a record: File too large; it holds the header and the first " +
                     std::to_string(n) + " records, each whole"),
            std::string::npos)
      << err;
  EXPECT_NE(j["log_error"].get<std::string>().find("File too large"), std::string::npos);
  const nlohmann::json s = nlohmann::json::parse(readFile(path("full.csv.summary.json")));
  EXPECT_EQ(s["records"].get<long>(), n);
  EXPECT_TRUE(s.contains("write_error"));
  // The emulator received one motor frame more than the robot's cycles: the safe posture.
  const std::string emu = readFile(path("emulate.err"));
  const auto at = emu.find("motor frames ");
  ASSERT_NE(at, std::string::npos) << emu;
  EXPECT_EQ(std::stol(emu.substr(at + 13)), j["link"]["cycles"].get<long>() + 1) << emu;

  const std::string dev2 = startEmulator({});
  ASSERT_FALSE(dev2.empty());
  EXPECT_EQ(run("devfull", {"robot", "--port", dev2, "--duration", "2", "--log", "/dev/full", "--json"}), 1);
  EXPECT_EQ(stopEmulator(), 0);
  const std::string err2 = readFile(path("devfull.err"));
  EXPECT_NE(err2.find("/dev/full: cannot write the header: No space left on device; nothing was written to it"), std::string::npos)
      << err2;
  EXPECT_FALSE(std::ifstream("/dev/full.summary.json").good()) << "a file was created beside the device";
  EXPECT_NE(readFile(path("emulate.err")).find("motor frames 0,"), std::string::npos) << "the robot was moved";
}

// Issue 33, class 5: a second amos robot (or amos log) on a port one already drives is refused
// at once (exit 1, nothing sent); the first runs on undisturbed.
TEST_F(Commands, TwoHostsCannotShareOnePort) {
  AMOS_SKIP_WITHOUT_PTY();
  const std::string dev = startEmulator({});
  ASSERT_FALSE(dev.empty());
  Subprocess first({kAmos, "robot", "--port", dev, "--duration", "3", "--log", path("first.csv"), "--json"}, path("first.out"),
                   path("first.err"));
  // Wait until the first host is on the link (its log has a record), not a fixed time: a loaded
  // machine may take longer than any fixed pause to start it.
  const auto lines = [&] { const std::string t = readFile(path("first.csv")); return std::count(t.begin(), t.end(), '\n'); };
  for (int i = 0; i < 400 && lines() < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  EXPECT_EQ(run("second", {"robot", "--port", dev, "--duration", "1", "--log", path("second.csv")}), 1);
  EXPECT_NE(readFile(path("second.err")).find(dev + ": in use by another process"), std::string::npos)
      << readFile(path("second.err"));
  EXPECT_EQ(run("listener", {"log", "--port", dev, "--duration", "1", "--log", path("listener.csv")}), 1);
  EXPECT_NE(readFile(path("listener.err")).find("in use by another process"), std::string::npos);
  ASSERT_EQ(first.wait(20), 0) << readFile(path("first.err"));
  EXPECT_EQ(stopEmulator(), 0);
  const nlohmann::json j = jsonOf("first");
  EXPECT_EQ(j["link"]["cycles"], 81);
  EXPECT_EQ(j["link"]["skipped"].get<int>(), 0) << "the second host disturbed the first";
}

// Issue 33, class 8: a FIFO as amos robot's log is a stream to its reader: without one the
// command fails at once (it blocked for ever after opening the port), with one the reader gets
// every record and no summary file is made beside the FIFO.
TEST_F(Commands, ALogFifoWithoutAReaderFailsAtOnceAndWithOneIsAStream) {
  AMOS_SKIP_WITHOUT_PTY();
  const std::string fifo = path("log.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const std::string dev = startEmulator({});
  ASSERT_FALSE(dev.empty());
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(run("noreader", {"robot", "--port", dev, "--duration", "1", "--log", fifo}, 10), 1);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_NE(readFile(path("noreader.err")).find(fifo + ": a FIFO with no reader (start its reader first"), std::string::npos)
      << readFile(path("noreader.err"));
  std::string got;
  std::thread reader([&] {
    const int fd = ::open(fifo.c_str(), O_RDONLY);
    char buf[4096];
    for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) got.append(buf, static_cast<std::size_t>(n));
    ::close(fd);
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(run("reader", {"robot", "--port", dev, "--duration", "1", "--log", fifo, "--json"}, 20), 0)
      << readFile(path("reader.err"));
  reader.join();
  EXPECT_EQ(stopEmulator(), 0);
  EXPECT_EQ(std::count(got.begin(), got.end(), '\n'), 1 + 27) << "header and one record per cycle";
  const nlohmann::json j = jsonOf("reader");
  EXPECT_TRUE(j["log_summary_file"].is_null());
  EXPECT_FALSE(std::ifstream(fifo + ".summary.json").good());
}

TEST_F(Commands, LogSendsRequestsOnly) {
  AMOS_SKIP_WITHOUT_PTY();
  const std::string dev = startEmulator({"--pacing", "lockstep"});
  ASSERT_FALSE(dev.empty());
  ASSERT_EQ(run("log", {"log", "--port", dev, "--duration", "1", "--log", path("current.csv"), "--json"}), 0)
      << readFile(path("log.err"));
  EXPECT_EQ(stopEmulator(), 0);
  const std::string err = readFile(path("emulate.err"));
  EXPECT_NE(err.find("motor frames 0,"), std::string::npos) << err;
  const Csv log = readCsv(path("current.csv"));
  EXPECT_EQ(log.rows.size(), 27u);
  EXPECT_EQ(log.rows[0][log.col("cmd_TR0")], "nan");
  const Aligned a = align(log, readCsv(path("truth.csv")));
  EXPECT_EQ(a.compared, 27);
  EXPECT_EQ(a.mismatched_raw, 0);
  // Nothing was commanded: validate refuses to predict.
  EXPECT_EQ(run("val", {"validate", path("current.csv")}), 1);
  EXPECT_NE(readFile(path("val.err")).find("no commands logged"), std::string::npos);
}

TEST_F(Commands, MalformedLogsNameFileAndLine) {
  std::string header = "t_s,cycle,fresh,current_raw,current_a,power_w";
  for (const char* m : {"TR0", "TR1", "TR2", "TL0", "TL1", "TL2", "CR0", "CR1", "CR2", "CL0", "CL1", "CL2", "FR0",
                        "FR1", "FR2", "FL0", "FL1", "FL2", "BJ"})
    header += std::string(",cmd_") + m;
  auto row = [](double t, int cycle, const std::string& raw) {
    std::string r = std::to_string(t) + "," + std::to_string(cycle) + ",1," + raw + ",0.5,2.5";
    for (int i = 0; i < 19; ++i) r += ",0.1";
    return r;
  };
  auto check = [&](const std::string& name, const std::string& text, const std::string& expect) {
    std::ofstream(path(name)) << text;
    EXPECT_EQ(run(name, {"validate", path(name)}), 1) << name;
    const std::string err = readFile(path(name + ".err"));
    EXPECT_NE(err.find(path(name) + expect), std::string::npos) << err;
  };
  check("truncated.csv", header + "\n" + row(0.0, 1, "130") + "\n" + row(0.037, 2, "130").substr(0, 40) + "\n", ":3: ");
  check("badnum.csv", header + "\n" + row(0.0, 1, "130") + "\n" + row(0.037, 2, "13x") + "\n", ":3: column current_raw");
  check("time.csv", header + "\n" + row(0.1, 1, "130") + "\n" + row(0.05, 2, "130") + "\n", ":3: t_s");
  check("nocol.csv", "t_s,cycle\n0,1\n", ":1: missing column");
  check("blankheader.csv", "\r\n" + row(0.0, 1, "130") + "\n", ":1: empty header line");
  // A trailing comma in the header is an empty column name, not one column fewer.
  check("emptyname.csv", header + ",\n" + row(0.0, 1, "130") + ",\n", ":1: column 26 has an empty name");
  EXPECT_EQ(run("missing", {"validate"}), 2);
  EXPECT_EQ(run("nofile", {"validate", path("nothere.csv")}), 1);
}

TEST_F(Commands, BadUsageExitsTwo) {
  EXPECT_EQ(run("u1", {"emulate", "--pacing", "fast"}), 2);
  EXPECT_EQ(run("u2", {"emulate", "--inject", "noise=2"}), 2);
  EXPECT_EQ(run("u3", {"emulate", "--inject", "bogus=1"}), 2);
  EXPECT_EQ(run("u4", {"robot", "--gait", "wave"}), 2);
  EXPECT_EQ(run("u5", {"robot", "--port", "/dev/null", "--gait", "nope"}), 2);
  EXPECT_EQ(run("u6", {"log", "--port", "/dev/null"}), 2);
  EXPECT_NE(readFile(path("u4.err")).find("--port"), std::string::npos);
  EXPECT_EQ(run("u7", {"robot", "--port", path("no-such-tty")}), 1);
  EXPECT_EQ(run("h", {"emulate", "--help"}), 0);
}

}  // namespace
