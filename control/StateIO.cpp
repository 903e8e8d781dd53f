#include "control/StateIO.h"
#include "common/WholeNumber.h"
#include "common/ParseJson.h"
#include "common/ReadFile.h"
#include "records/AtomicFile.h"

#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace amos::control {

using nlohmann::json;

namespace {

json readFile(const std::string& path) {
  const std::string text = amos::readFileLimited(path, amos::kJsonFileLimit);
  try {
    return amos::parseJson(text, path);
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON (" + e.what() + ")");
  }
}

// Whole or absent, and never through a link (records/AtomicFile.h); nlohmann writes doubles
// round-trip exact.
void writeFile(const std::string& path, const json& j) { amos::records::writeFileAtomic(path, j.dump(1) + "\n"); }

// One field list (stateIO) serves both directions: Writer fills a json object, Reader
// checks and reads it, naming "file: field" on any mismatch.
struct Writer {
  json j = json::object();
  void num(const char* k, double v) { j[k] = v; }
  void integer(const char* k, long v) { j[k] = v; }
  void flag(const char* k, bool v) { j[k] = v; }
  template <class V> void vec(const char* k, const V& v) {
    json a = json::array();
    for (int i = 0; i < static_cast<int>(v.size()); ++i) a.push_back(v[i]);
    j[k] = a;
  }
  Writer sub(const char*) const { return {}; }
  void put(const char* k, const Writer& w) { j[k] = w.j; }
};

struct Reader {
  const json* j;
  std::string file, prefix;
  [[noreturn]] void fail(const std::string& k, const std::string& what) const {
    throw std::runtime_error(file + ": field '" + prefix + k + "' " + what);
  }
  const json& at(const char* k) const {
    if (!j->is_object() || !j->contains(k)) fail(k, "is missing");
    return (*j)[k];
  }
  void num(const char* k, double& v) const {
    const json& x = at(k);
    if (!x.is_number()) fail(k, "must be a number");
    v = x.get<double>();
  }
  void integer(const char* k, long& v) const {
    const json& x = at(k);
    const auto w = wholeNumber(x);  // 20.0 is 20
    if (!w || *w < std::numeric_limits<long>::min() || *w > std::numeric_limits<long>::max()) fail(k, "must be an integer");
    v = static_cast<long>(*w);
  }
  void integer(const char* k, int& v) const {
    long l = 0;
    integer(k, l);
    if (l < std::numeric_limits<int>::min() || l > std::numeric_limits<int>::max()) fail(k, "is out of range");
    v = static_cast<int>(l);
  }
  void flag(const char* k, bool& v) const {
    const json& x = at(k);
    if (!x.is_boolean()) fail(k, "must be true or false");
    v = x.get<bool>();
  }
  template <class V> void vec(const char* k, V& v) const {
    const json& x = at(k);
    if (!x.is_array() || x.size() != static_cast<size_t>(v.size()))
      fail(k, "must be an array of " + std::to_string(v.size()) + " numbers");
    for (int i = 0; i < static_cast<int>(v.size()); ++i) {
      if (!x[i].is_number()) fail(k, "must contain numbers only");
      v[i] = x[i].get<double>();
    }
  }
  Reader sub(const char* k) const { return {&at(k), file, prefix + k + "."}; }
  void put(const char*, const Reader&) const {}
};

template <class A, class F> void group(A& a, const char* key, F&& body) {
  auto g = a.sub(key);
  body(g);
  a.put(key, g);
}

template <class A, int N> void netIO(A& a, Network<N>& n) {
  a.vec("act", n.act);
  a.vec("out", n.out);
  a.vec("input", n.input);
}

// Weights are not stored: they are rebuilt from the configuration (the CPG's are set
// from c in every step).
template <class A> void stateIO(A& a, ControllerState& s) {
  a.integer("step", s.step);
  a.integer("steps_since_rho1_change", s.steps_since_rho1_change);
  group(a, "feet", [&](auto& g) { g.vec("out", s.feet.out); });
  group(a, "ir", [&](auto& g) { g.vec("acc", s.ir.acc); g.vec("out", s.ir.out); });
  for (int k = 0; k < 2; ++k) {
    IcoLearner& l = s.ico[k];
    group(a, k == 0 ? "ico_right" : "ico_left", [&](auto& g) {
      g.num("a1", l.a1); g.num("x1", l.x1); g.num("a0", l.a0); g.num("x0", l.x0);
      g.num("d_reflex", l.d_reflex); g.num("drho1", l.drho1); g.num("rho1", l.rho1);
      g.num("learner", l.learner); g.num("dyn_lowpass", l.dyn_lowpass);
      g.num("prolong", l.prolong); g.num("bjc_in", l.bjc_in);
      g.flag("reflex_latch", l.reflex_latch);
      g.vec("delay_buffer", l.delay.buffer); g.integer("delay_pos", l.delay.pos);
    });
  }
  a.num("switch_out", s.switch_out);
  a.vec("steer", s.steer);
  a.vec("steer_out", s.steer_out);
  group(a, "cpg", [&](auto& g) { netIO(g, s.cpg.net); });
  for (int k = 0; k < 2; ++k) {
    auto& c = s.pcpg.ch[k];
    group(a, k == 0 ? "pcpg0" : "pcpg1", [&](auto& g) {
      g.num("set", c.set); g.num("count_up", c.count_up); g.num("count_down", c.count_down);
      g.num("len_up", c.len_up); g.num("len_down", c.len_down); g.num("out", c.out);
    });
  }
  group(a, "psn", [&](auto& g) { netIO(g, s.psn.net); });
  group(a, "vrn_left", [&](auto& g) { netIO(g, s.vrn_left.net); });
  group(a, "vrn_right", [&](auto& g) { netIO(g, s.vrn_right.net); });
  group(a, "motor_neurons", [&](auto& g) { netIO(g, s.mn.net); });
  group(a, "delays", [&](auto& g) {
    auto& d = s.delays;
    g.vec("tr", d.tr.buffer); g.vec("tl", d.tl.buffer); g.vec("ctr", d.ctr.buffer);
    g.vec("fti", d.fti.buffer); g.vec("ftim", d.ftim.buffer);
    g.integer("tr_pos", d.tr.pos); g.integer("tl_pos", d.tl.pos);
    g.integer("ctr_pos", d.ctr.pos); g.integer("fti_pos", d.fti.pos);
    g.integer("ftim_pos", d.ftim.pos);
    g.vec("ctr_prev", d.ctr_prev); g.vec("ctr_now", d.ctr_now);
  });
  a.vec("pre", s.pre);
  a.vec("delta_tc", s.delta_tc);
  for (int leg = 0; leg < kLegs; ++leg) {
    auto& r = s.search[leg];
    const std::string key = std::string("search_") + legName(leg);
    group(a, key.c_str(), [&](auto& g) {
      netIO(g, r.model);
      g.num("error", r.error); g.num("error_old", r.error_old);
      g.num("error_neg", r.error_neg); g.num("acc_error", r.acc_error);
    });
  }
  a.vec("acc_error", s.acc_error);
  a.vec("tc_error", s.tc_error);
  group(a, "bjc", [&](auto& g) { netIO(g, s.bjc.net); });
  a.vec("bjc_net_in", s.bjc_net_in);
  group(a, "avoidance", [&](auto& g) {
    g.num("heading_ref", s.avoid.heading_ref); g.num("pending_rad", s.avoid.pending_rad);
    g.integer("since_stage", s.avoid.since_stage); g.integer("since_trigger", s.avoid.since_trigger);
    g.flag("armed", s.avoid.armed); g.integer("turns", s.avoid.turns);
  });
  a.vec("cmd", s.cmd.cmd);
}

}  // namespace

void saveRho1(const std::string& path, const Rho1& r) {
  writeFile(path, json{{"rho1_right", r.right}, {"rho1_left", r.left}});
}

Rho1 loadRho1(const std::string& path) {
  const json j = readFile(path);
  Reader rd{&j, path, ""};
  Rho1 r;
  rd.num("rho1_right", r.right);
  rd.num("rho1_left", r.left);
  return r;
}

void saveState(const std::string& path, const ControllerState& s) {
  Writer w;
  ControllerState copy = s;
  stateIO(w, copy);
  w.j["format"] = "amos-controller-state-2";
  writeFile(path, w.j);
}

ControllerState loadState(const std::string& path, const ControllerConfig& cfg) {
  const json j = readFile(path);
  ControllerState s = makeState(cfg);
  Reader rd{&j, path, ""};
  stateIO(rd, s);
  // A delay line's write position indexes its buffer: out of range it would write outside
  // it on the next step (found by fuzzing, tests/fuzz/regressions/controller_state/).
  auto position = [&](const DelayLine& d, const std::string& field) {
    if (d.pos < 0 || d.pos >= static_cast<int>(d.buffer.size()))
      throw std::runtime_error(path + ": field '" + field + "' must be in [0, " + std::to_string(d.buffer.size()) + ")");
  };
  position(s.ico[0].delay, "ico_right.delay_pos");
  position(s.ico[1].delay, "ico_left.delay_pos");
  position(s.delays.tr, "delays.tr_pos");
  position(s.delays.tl, "delays.tl_pos");
  position(s.delays.ctr, "delays.ctr_pos");
  position(s.delays.fti, "delays.fti_pos");
  position(s.delays.ftim, "delays.ftim_pos");
  return s;
}

}  // namespace amos::control
