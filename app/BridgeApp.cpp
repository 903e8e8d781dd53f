#include "app/BridgeApp.h"

#include <cstdlib>
#include <map>
#include <vector>

#include "common/SplitFields.h"
#include "common/StopFlag.h"

namespace amos::app {

volatile std::sig_atomic_t StopSignals::signo_ = 0;

// The one flag of common/StopFlag.h, so that the readers below app/ see a stop too.
std::atomic<bool>& StopSignals::flag() { return amos::stopRequested(); }

void StopSignals::handler(int sig) {
  signo_ = sig;
  flag().store(true);
}

const char* StopSignals::name(int signo) {
  return signo == SIGINT ? "SIGINT" : signo == SIGTERM ? "SIGTERM" : signo == SIGHUP ? "SIGHUP" : "a signal";
}

StopSignals::StopSignals() {
  flag().store(false);
  signo_ = 0;
  struct sigaction sa {};
  sa.sa_handler = &StopSignals::handler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
  sigaction(SIGHUP, &sa, &old_hup_);
  struct sigaction ign {};
  ign.sa_handler = SIG_IGN;
  sigemptyset(&ign.sa_mask);
  sigaction(SIGPIPE, &ign, &old_pipe_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
  sigaction(SIGHUP, &old_hup_, nullptr);
  sigaction(SIGPIPE, &old_pipe_, nullptr);
}

void addSerialConfigOption(po::options_description& o) {
  o.add_options()("serial-config", po::value<std::string>(), "serial link data file (default: data/amos2_serial.json)");
}

bridge::SerialConfig serialConfigFromOptions(const po::variables_map& vm) {
  return bridge::loadSerialConfig(vm.count("serial-config") ? vm["serial-config"].as<std::string>()
                                                            : bridge::defaultSerialConfigPath());
}

void addFaultOptions(po::options_description& o) {
  o.add_options()
      ("inject", po::value<std::string>(), "faults as key=value,... (keys below)")
      ("noise-bytes", po::value<double>(), "probability per answer of 1..noise-max random bytes inserted into it")
      ("drop-bytes", po::value<double>(), "probability per answer byte of leaving it out")
      ("delay-ms", po::value<double>(), "delay answers by MS milliseconds (every answer unless --delay-prob)")
      ("delay-prob", po::value<double>(), "probability per answer of the delay")
      ("silence", po::value<double>(), "probability per request of not answering")
      ("rx-drop", po::value<double>(), "probability per received byte of losing it")
      ("disconnect-after", po::value<double>(), "close the line S seconds after the start");
}

std::string faultHelp() {
  return "Faults (--inject KEY=VALUE,... or the single options): noise=RATE (answers with inserted random\n"
         "bytes), noise-max=N (1..N bytes, default 3), drop=RATE (per answer byte), delay=MS, delay-prob=P\n"
         "(default 1 when delay is given), silence=RATE (unanswered requests), rx-drop=RATE (host bytes lost),\n"
         "disconnect-after=S (the line is closed; the emulator exits). All from --seed.\n";
}

namespace {
// "--noise-bytes" or "--inject noise=...": where a fault's value came from, for messages.
using Sources = std::map<std::string, std::string>;
std::string named(const Sources& src, const std::string& key) {
  const auto it = src.find(key);
  return "fault " + key + " (" + (it == src.end() ? "--inject " + key : it->second) + ")";
}
double probability(const std::string& cmd, const Sources& src, const std::string& key, double v) {
  if (!(v >= 0 && v <= 1)) throw UsageError(cmd + ": " + named(src, key) + " must be a probability in [0, 1]");
  return v;
}
}  // namespace

bridge::FaultInjection faultsFromOptions(const po::variables_map& vm, std::uint32_t seed, const std::string& cmd) {
  std::map<std::string, double> kv;
  Sources src;
  if (vm.count("inject")) {
    // Every item counts ("noise=0.1," has an empty last one): an empty one is refused, not
    // skipped, as a fault meant to follow it would be lost without a word.
    const std::string spec = vm["inject"].as<std::string>();
    const std::vector<std::string> items = splitFields(spec);
    for (size_t i = 0; i < items.size(); ++i) {
      const std::string& item = items[i];
      if (item.empty())
        throw UsageError(cmd + ": --inject: empty item " + std::to_string(i + 1) + " of " + std::to_string(items.size()) +
                         " in '" + spec + "' (faults are key=value, separated by ',')");
      const auto eq = item.find('=');
      if (eq == std::string::npos) throw UsageError(cmd + ": --inject: '" + item + "' is not key=value");
      const std::string key = item.substr(0, eq), val = item.substr(eq + 1);
      static const char* keys[] = {"noise", "noise-max", "drop", "delay", "delay-prob", "silence", "rx-drop",
                                   "disconnect-after"};
      bool known = false;
      for (const char* k : keys) known = known || key == k;
      if (!known) throw UsageError(cmd + ": --inject: unknown fault '" + key + "'");
      char* end = nullptr;
      const double v = std::strtod(val.c_str(), &end);
      if (val.empty() || *end != '\0') throw UsageError(cmd + ": --inject: " + key + "=" + val + " is not a number");
      if (kv.count(key)) throw UsageError(cmd + ": --inject: " + key + " given twice");
      kv[key] = v;
      src[key] = "--inject " + key + "=" + val;
    }
  }
  auto flag = [&](const char* opt, const char* key) {
    if (!vm.count(opt)) return;
    if (kv.count(key)) throw UsageError(cmd + ": fault " + key + " given twice (--" + opt + " and --inject)");
    kv[key] = vm[opt].as<double>();
    src[key] = std::string("--") + opt;
  };
  flag("noise-bytes", "noise");
  flag("drop-bytes", "drop");
  flag("delay-ms", "delay");
  flag("delay-prob", "delay-prob");
  flag("silence", "silence");
  flag("rx-drop", "rx-drop");
  flag("disconnect-after", "disconnect-after");

  bridge::FaultInjection f;
  f.seed = seed;
  if (kv.count("noise")) f.noise_prob = probability(cmd, src, "noise", kv["noise"]);
  if (kv.count("noise-max")) {
    const double n = kv["noise-max"];
    if (!(n >= 1 && n <= 64) || n != static_cast<int>(n)) throw UsageError(cmd + ": " + named(src, "noise-max") + " must be an integer in 1..64");
    f.noise_max_bytes = static_cast<int>(n);
  }
  if (kv.count("drop")) f.drop_prob = probability(cmd, src, "drop", kv["drop"]);
  if (kv.count("delay")) {
    const double ms = kv["delay"];
    if (!(ms >= 0 && ms <= 10000)) throw UsageError(cmd + ": " + named(src, "delay") + " must be in [0, 10000] ms");
    f.delay_s = ms / 1000.0;
    f.delay_prob = 1.0;
  }
  if (kv.count("delay-prob")) {
    if (!kv.count("delay")) throw UsageError(cmd + ": " + named(src, "delay-prob") + " needs a delay");
    f.delay_prob = probability(cmd, src, "delay-prob", kv["delay-prob"]);
  }
  if (kv.count("silence")) f.silence_prob = probability(cmd, src, "silence", kv["silence"]);
  if (kv.count("rx-drop")) f.rx_drop_prob = probability(cmd, src, "rx-drop", kv["rx-drop"]);
  if (kv.count("disconnect-after")) {
    const double s = kv["disconnect-after"];
    if (!(s >= 0 && s <= 1e6)) throw UsageError(cmd + ": " + named(src, "disconnect-after") + " must be in [0, 1e6] s");
    f.disconnect_after_s = s;
  }
  return f;
}

}  // namespace amos::app
