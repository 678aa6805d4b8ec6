# One-off measurements behind a claim in docs/performance.md, built on request only
# (`cmake --build build --target ogmp_probe_onednn_lstm ogmp_probe_onednn_peak`).
if(OGMP_HAVE_ONEDNN)
  add_executable(ogmp_probe_onednn_lstm EXCLUDE_FROM_ALL onednn_lstm_probe.cpp)
  target_include_directories(ogmp_probe_onednn_lstm SYSTEM PRIVATE ${OGMP_DNNL_INCLUDE_DIR})
  target_link_libraries(ogmp_probe_onednn_lstm PRIVATE ogmp::rl ${OGMP_DNNL_LIBRARY}
                        ${OGMP_GOMP_LIBRARY})
  add_executable(ogmp_probe_onednn_peak EXCLUDE_FROM_ALL onednn_gemm_peak_probe.cpp)
  target_include_directories(ogmp_probe_onednn_peak SYSTEM PRIVATE ${OGMP_DNNL_INCLUDE_DIR})
  target_link_libraries(ogmp_probe_onednn_peak PRIVATE ${OGMP_DNNL_LIBRARY} ${OGMP_GOMP_LIBRARY})
endif()
