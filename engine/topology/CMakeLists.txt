# Body topology: Gabriel graph, outline and chambers. Compiled without floating-point
# contraction: whether a*b + c*d becomes an FMA is the compiler's choice per expression, and
# the fast Gabriel graph must round its predicate exactly as the brute-force reference does.
# -Wno-psabi: without AVX-512 GCC notes that passing 8-double vectors by value has another ABI;
# they only pass between internal functions of one file.
add_library(animat_topology STATIC topology_gabriel.cc topology_faces.cc)
target_link_libraries(animat_topology PUBLIC animat_base Eigen3::Eigen)
target_compile_options(animat_topology PRIVATE -ffp-contract=off -Wno-psabi)
