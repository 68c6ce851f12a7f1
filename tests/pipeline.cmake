# test-pipeline draws through headless OpenGL (the OpenGL comparison): it carries Mesa's
# LeakSanitizer suppressions (tests/lsan_mesa.supp) in its binary, as test-headless does
# (tests/headless.cmake writes the generated file), so that it is clean under -DGFX_SANITIZE=ON.
if(TARGET test-pipeline)
    file(READ "${CMAKE_CURRENT_LIST_DIR}/lsan_mesa.supp" _pipeline_lsan_text)
    file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/generated/lsan_mesa_supp.inc"
         CONTENT "R\"supp(@_pipeline_lsan_text@)supp\"\n" @ONLY)
    target_include_directories(test-pipeline PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
    target_compile_definitions(test-pipeline PRIVATE GFX_LSAN_MESA_SUPPRESSIONS=1)
endif()
