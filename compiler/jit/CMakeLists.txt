# Codegen's modules to native code, in this process (CompileModel) or to a
# file (EmitNative); the only library that touches LLVM's ORC JIT and its
# native back end.
add_library(cdpm_jit jit_session.cpp native_code.cpp compile_model.cpp emit_native.cpp)
target_link_libraries(cdpm_jit PUBLIC cdpm_options cdpm_codegen cdpm_llvm Threads::Threads)
cdpm_stage_headers(cdpm_jit compiler/jit)
