# The network's benchmarks (speed per character, runaway share, Tesseract CER next to the font
# engine) and its README figures. Not a unit test: run bench/rnn/run.sh.
if(TARGET penscript_rnn)
  add_executable(rnn_bench rnn_bench.cpp rnn_speed.cpp)
  target_link_libraries(rnn_bench PRIVATE penscript_rnn penscript_legibility penscript_warnings)
  if(TARGET penscript_font)
    target_link_libraries(rnn_bench PRIVATE penscript_font)
    target_compile_definitions(rnn_bench PRIVATE RNN_BENCH_HAVE_FONT)
  endif()
endif()
