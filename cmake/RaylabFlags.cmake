# Compiler settings as INTERFACE targets: a target opts in by linking them, nothing is global.
#
#   raylab::warnings   the warnings raylab's own code must be clean of (errors in the dev preset)
#   raylab::numerics   the floating-point rules for every target whose numbers are compared with
#                      references (the framework, the renderer, the solutions, the probes)
#   raylab::sanitize   AddressSanitizer + UndefinedBehaviorSanitizer when RAYLAB_SANITIZE is on

add_library(raylab_warnings INTERFACE)
add_library(raylab::warnings ALIAS raylab_warnings)
target_compile_options(raylab_warnings INTERFACE
  -Wall                 # the usual suspects: unused values, missing returns, bad printf formats
  -Wextra               # unused parameters, signed/unsigned comparisons, empty bodies
  -Wpedantic            # extensions that would not compile on another compiler
  -Wshadow              # a local that hides a member or an outer variable
  -Wconversion          # silent narrowing, e.g. double -> float or size_t -> int
  -Wsign-conversion     # silent signed <-> unsigned changes (negative sizes, indices)
  -Wold-style-cast      # C casts hide what kind of conversion happens
  -Wnon-virtual-dtor    # a polymorphic class deleted through its base
  -Woverloaded-virtual  # a derived function that hides instead of overriding
  -Wnull-dereference    # paths the optimizer proves dereference null
  -Wdouble-promotion    # float silently promoted to double (Color is float on purpose)
  -Wformat=2            # format strings that are not literals
  -Wimplicit-fallthrough)  # a switch case that runs into the next one
if(RAYLAB_WARNINGS_AS_ERRORS)
  target_compile_options(raylab_warnings INTERFACE -Werror)
endif()

add_library(raylab_numerics INTERFACE)
add_library(raylab::numerics ALIAS raylab_numerics)
target_compile_options(raylab_numerics INTERFACE
  # No fused multiply-add contraction. With g++ 12, `-O2 -mfma` against `-O2` changed 6 pixels of
  # a 1 MPixel 8-bit render: a*b+c fused into one rounding instead of two moves a value across a
  # rounding boundary. With contraction off the two builds give equal images, so a student's
  # machine, the grader's and the one that made the reference images agree to the bit.
  # framework/src/fp_contract_test.cpp fails if this flag goes missing.
  -ffp-contract=off
  # Keep IEEE semantics: NaN and Inf checks must not be optimised away.
  -fno-fast-math)

add_library(raylab_sanitize INTERFACE)
add_library(raylab::sanitize ALIAS raylab_sanitize)
if(RAYLAB_SANITIZE)
  set(raylab_sanitizer_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined
                             -fno-omit-frame-pointer)
  target_compile_options(raylab_sanitize INTERFACE ${raylab_sanitizer_flags})
  target_link_options(raylab_sanitize INTERFACE ${raylab_sanitizer_flags})
endif()

# raylab_target_defaults(<target>)
#   The settings every raylab target shares: C++17, warnings, sanitizers when asked for.
function(raylab_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_link_libraries(${target} PRIVATE raylab::warnings raylab::sanitize)
endfunction()
