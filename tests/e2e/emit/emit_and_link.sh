#!/bin/sh
# emit_and_link.sh CDPM CC SOURCE_DIR WORK_DIR INCLUDE_DIR SUPPORT_LIBRARY [LINK_FLAGS]: `cdpm emit --obj`
# three models, link each into a C program with the system C compiler as
# docs/abi.md describes, run the programs. The ODE form of a nonlinear loop
# calls cdpm_solve_dense, from SUPPORT_LIBRARY (libcdpm_codegen_support.a), and
# the ODE form of a DAE is linked as docs/abi.md says for any solved block;
# LINK_FLAGS are what an instrumented SUPPORT_LIBRARY needs besides.
set -eu
cdpm=$1 cc=$2 source_dir=$3 work_dir=$4 include_dir=$5 support=$6 link_flags=${7:-}
mkdir -p "$work_dir"
flags="-std=c11 -Wall -Wextra -Werror -I $include_dir"
"$cdpm" emit "$source_dir/decay.cdpm" --obj "$work_dir/decay.o"
"$cc" $flags -o "$work_dir/use_decay" "$source_dir/use_decay.c" "$work_dir/decay.o" -lm
"$work_dir/use_decay"
"$cdpm" emit "$source_dir/../models/friction_loop.cdpm" --solver-type ODE --obj "$work_dir/friction_loop.o"
"$cc" $flags -o "$work_dir/use_friction" "$source_dir/use_friction.c" "$work_dir/friction_loop.o" "$support" $link_flags -lm
"$work_dir/use_friction"
"$cdpm" emit "$source_dir/../models/dae_root.cdpm" --solver-type ODE --obj "$work_dir/dae_root.o"
"$cc" $flags -o "$work_dir/use_dae_root" "$source_dir/use_dae_root.c" "$work_dir/dae_root.o" "$support" $link_flags -lm
"$work_dir/use_dae_root"
