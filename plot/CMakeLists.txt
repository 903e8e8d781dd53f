# amos_plot: the gnuplot driver and the readers of what amos writes, for amos report and amos
# render. Gnuplot (number format, CSV text, style.gp, figure scripts, running gnuplot, PDF
# dates), Program (running an external tool: gnuplot, ffmpeg), InputFile (a file read whole,
# JSON with file:line errors, InputError) and SeriesCsv (a trial's time series and other CSV
# files as columns). Plain C++17: may include common/ and world/ (the gait list in style.gp),
# nothing else of amos; render/ and reports/ link it, and experiments/ for readCsv (the
# emulator's log). Namespace amos::reports (as before the move).
add_library(amos_plot Gnuplot.cpp Program.cpp InputFile.cpp SeriesCsv.cpp)
target_include_directories(amos_plot PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(amos_plot PUBLIC amos_world nlohmann_json::nlohmann_json PRIVATE amos_common)
