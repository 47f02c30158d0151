# seabem::green — Rankine panel integrals + image terms + swappable wave term (deep, finite depth).
add_library(seabem_green_rankine STATIC
  src/rankine.cpp
  src/rankine_avx2.cpp  # AVX2 + FMA four-point quadrature sums, chosen at run time
)
target_include_directories(seabem_green_rankine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(seabem_green_rankine PUBLIC seabem_mesh_core PRIVATE seabem::core)  # Gauss-Legendre rules

add_library(seabem_green_deep STATIC
  src/wave_deep.cpp
  src/wave_deep_avx2.cpp  # AVX2 + FMA kernel, chosen at run time (function target attributes)
)
target_include_directories(seabem_green_deep PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(seabem_green_deep PUBLIC seabem_mesh_core)
# Lets -march builds (SEABEM_NATIVE) fuse multiply-adds in the wave-term kernel (ISO mode turns
# contraction off); no effect on baseline x86-64.
target_compile_options(seabem_green_deep PRIVATE -ffp-contract=fast)

add_library(seabem_green_finite STATIC
  src/wave_finite_depth.cpp
)
target_include_directories(seabem_green_finite PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(seabem_green_finite PUBLIC seabem_mesh_core
                      PRIVATE seabem::core seabem_green_deep)  # dispersion, Gauss rule; deep PV integral of the corner

# The composite: Rankine + images + wave term integrated over panels, factory, point evaluation.
add_library(seabem_green STATIC
  src/green.cpp
  src/composite.cpp
)
target_include_directories(seabem_green PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(seabem_green PUBLIC seabem_green_rankine seabem_green_deep seabem_green_finite
                      PRIVATE seabem::core OpenMP::OpenMP_CXX)
add_library(seabem::green ALIAS seabem_green)
