#include "plot/Gnuplot.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "plot/Program.h"
#include "world/Gaits.h"

namespace amos::reports {

std::string num(double v) { return num(v, "%.6g"); }

std::string num(double v, const char* fmt) {
  if (!std::isfinite(v)) return "NaN";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  std::string s = buf;
  if (s == "-0") s = "0";
  return s;
}

std::string csvText(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::string out;
  for (std::size_t i = 0; i < header.size(); ++i) out += (i ? "," : "") + header[i];
  out += "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) out += (i ? "," : "") + r[i];
    out += "\n";
  }
  return out;
}

std::string gpString(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o;
}

std::string styleScript() {
  return R"(# style.gp: the look shared by every figure of this bundle. Edit it to restyle all figures,
# then re-run a figure's script in this directory (e.g. `gnuplot fig14.gp`, or
# `for f in *.gp; do [ "$f" = style.gp ] || gnuplot "$f"; done` for all of them).
set encoding utf8
set datafile separator ","
set datafile columnheaders   # every CSV here starts with a header line
FONT = "DejaVu Sans"
# Okabe-Ito colours (colour-blind safe); gaits use linetypes 1-6 in the order of c
# ()" + world::gaitNames(", ") + R"(), with distinct markers.
set linetype 1 lc rgb "#0072B2" lw 2 pt 7 ps 1.3 dt solid
set linetype 2 lc rgb "#E69F00" lw 2 pt 5 ps 1.3 dt solid
set linetype 3 lc rgb "#009E73" lw 2 pt 9 ps 1.5 dt solid
set linetype 4 lc rgb "#D55E00" lw 2 pt 11 ps 1.5 dt solid
set linetype 5 lc rgb "#CC79A7" lw 2 pt 13 ps 1.4 dt solid
set linetype 6 lc rgb "#56B4E9" lw 2 pt 15 ps 1.4 dt solid
set linetype 7 lc rgb "#000000" lw 2 pt 1 ps 1.3 dt solid
set linetype 8 lc rgb "#999999" lw 2 pt 3 ps 1.3 dt solid
# Viridis (perceptually uniform, colour-blind safe) for heatmaps.
set palette defined (0 "#440154", 0.125 "#472d7b", 0.25 "#3b528b", 0.375 "#2c728e", 0.5 "#21918c", \
                     0.625 "#28ae80", 0.75 "#5ec962", 0.875 "#addc30", 1 "#fde725")
set grid back lc rgb "#dddddd" lw 1 dt solid
set border 3 lw 1.2 lc rgb "#333333"
set tics nomirror out scale 0.6
set key opaque box lc rgb "#cccccc" samplen 2.5 spacing 1.2
set style fill solid 0.85 border lc rgb "#333333"
set errorbars 1.5
# Sizes: W, H at the top of a figure's script are its layout in pixels at PX_PER_IN pixels per
# inch of the printed figure (W = 1050: 7 in, a double column; 525: 3.5 in, one column); text of
# 15 px is then 7.2 pt in print. SVG is drawn at W x H, PNG at DPI / PX_PER_IN times that with
# fonts, lines and points scaled alike (DPI dots per inch at the printed size), PDF at the
# printed size.
PX_PER_IN = 150.0
DPI = 300
S = DPI / PX_PER_IN
term(fmt, w, h) = fmt eq "svg" ? sprintf("set terminal svg size %d,%d dynamic enhanced font '%s,15' background rgb 'white'", w, h, FONT) : \
                  fmt eq "png" ? sprintf("set terminal pngcairo size %d,%d enhanced font '%s,15' fontscale %g linewidth %g pointscale %g background rgb 'white'", \
                                         int(w * S + 0.5), int(h * S + 0.5), FONT, S, S, S) : \
                  sprintf("set terminal pdfcairo size %.3fin,%.3fin enhanced font '%s,11' fontscale %g linewidth %g pointscale %g", \
                          w / PX_PER_IN, h / PX_PER_IN, FONT, 100 / PX_PER_IN, 100 / PX_PER_IN, 100 / PX_PER_IN)
)";
}

std::string figureScript(const std::string& id, const std::string& title, const std::string& data_files, int w, int h,
                         const std::string& body) {
  std::ostringstream s;
  s << "# " << id << ".gp: " << title << "\n"
    << "# Re-run in this directory: gnuplot " << id << ".gp  (writes " << id << ".svg, " << id << ".png, " << id
    << ".pdf)\n"
    << "# Data: " << data_files << "; shared look: style.gp. Made by amos report.\n"
    << "load \"style.gp\"\n"
    << "W = " << w << "; H = " << h << "  # layout px; printed at W/PX_PER_IN x H/PX_PER_IN in (style.gp)\n"
    << "do for [fmt in \"svg png pdf\"] {\n"
    << "eval term(fmt, W, H)\n"
    << "set output \"" << id << ".\".fmt\n"
    << body << (body.empty() || body.back() == '\n' ? "" : "\n") << "unset output\n"
    << "}\n";
  return s.str();
}

void runGnuplot(const std::string& gnuplot, const std::string& dir, const std::string& script) {
  try {
    runProgram({gnuplot, script}, dir, "Debian: apt-get install gnuplot-nox");
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    if (m.rfind("cannot run", 0) == 0) throw;
    throw std::runtime_error("gnuplot failed on " + dir + "/" + script + ":\n" + m.substr(m.find('\n') + 1));
  }
}

void stripPdfDates(const std::string& path) {
  std::string data;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    data = ss.str();
  }
  bool changed = false;
  for (const char* key : {"/CreationDate (D:", "/ModDate (D:"}) {
    std::size_t pos = 0;
    while ((pos = data.find(key, pos)) != std::string::npos) {
      pos += std::strlen(key);
      const char* fixed = "20000101000000";
      for (int i = 0; i < 14 && pos < data.size() && data[pos] >= '0' && data[pos] <= '9'; ++i, ++pos) data[pos] = fixed[i];
      // keep the length: a time-zone tail such as +01'00' becomes Z plus spaces is not needed,
      // cairo writes Z; anything else is left as it is.
      changed = true;
    }
  }
  if (!changed) return;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << data;
  if (!out) throw std::runtime_error(path + ": cannot write");
}

std::string gpZeroIfNaN(int col) {
  const std::string c = std::to_string(col);
  return "(strcol(" + c + ") eq \"NaN\" ? 0 : $" + c + ")";
}

}  // namespace amos::reports
