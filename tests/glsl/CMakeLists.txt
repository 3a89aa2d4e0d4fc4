# The GLSL paths. `cpu`: glslang only, or Mesa's llvmpipe through EGL and OSMesa (CI runs these
# on 2 cores, so renders stay at 320x180). `gpu`: the NVIDIA driver; skips, saying why, elsewhere.
isotrace_add_gtest(isotrace_glsl_emit_tests LABEL cpu
  SOURCES emit_test.cpp validate_test.cpp block_relocation_test.cpp
  LIBS isotrace_shader isotrace_common)
isotrace_add_gtest(isotrace_glsl_render_tests LABEL cpu
  SOURCES render_llvmpipe_test.cpp window_test.cpp uniform_block_test.cpp twin_test.cpp
    far_scenes_llvmpipe_test.cpp double_llvmpipe_test.cpp
    extra_rays_llvmpipe_test.cpp channel_sets_llvmpipe_test.cpp sample_count_llvmpipe_test.cpp
    gl_helpers_test.cpp
  LIBS isotrace_shader isotrace_compare)
isotrace_add_gtest(isotrace_glsl_gpu_tests LABEL gpu
  SOURCES render_nvidia_test.cpp
  LIBS isotrace_shader isotrace_compare)
