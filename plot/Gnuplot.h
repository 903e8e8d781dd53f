// gnuplot figures: the shared style file, one script per figure writing SVG, PNG and PDF,
// running gnuplot in the figure directory and making its PDF reproducible.
#pragma once

#include <string>
#include <vector>

namespace amos::reports {

// Number as text for CSV files and scripts: %.6g, NaN/inf as "NaN".
std::string num(double v);
std::string num(double v, const char* fmt);

// A CSV file's text from a header and rows of already formatted fields.
std::string csvText(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

// The bundle's figures/style.gp: fonts, Okabe-Ito line colours (linetypes 1-8), viridis
// palette, grid, and term(fmt, w, h) used by every figure script.
std::string styleScript();

// Printed sizes: a figure's layout is in pixels at kPxPerInch per printed inch (SVG at that
// size, PNG at kDpi / kPxPerInch times it, PDF at the printed size; style.gp). Every figure is
// at most a double column wide.
constexpr int kPxPerInch = 150;
constexpr int kDpi = 300;
constexpr int kDoubleColumnPx = 1050;  // 7 in
constexpr int kSingleColumnPx = 525;   // 3.5 in

// A figure script: header comment, `load "style.gp"`, then `body` once per format
// (svg, png, pdf) with the terminal and output set. w, h: layout pixels (above).
std::string figureScript(const std::string& id, const std::string& title, const std::string& data_files, int w, int h,
                         const std::string& body);

// Runs `gnuplot SCRIPT` with `dir` as working directory; throws std::runtime_error with
// gnuplot's messages when it fails or cannot be started.
void runGnuplot(const std::string& gnuplot, const std::string& dir, const std::string& script);

// Overwrites the date cairo puts in a PDF (/CreationDate, /ModDate) with a fixed one of the
// same length, so the file's byte offsets stay valid and re-runs give identical bytes.
void stripPdfDates(const std::string& path);

// Escaping for a gnuplot double-quoted string / an enhanced-text label.
std::string gpString(const std::string& s);

// A `using` expression for column `col` that is 0 where the CSV says NaN (the SD of one run).
// Tested on the text, not numerically: gnuplot 5.4 crashes on `$7==$7` over a one-row file
// whose column 7 is NaN when a labels plot follows.
std::string gpZeroIfNaN(int col);

}  // namespace amos::reports
