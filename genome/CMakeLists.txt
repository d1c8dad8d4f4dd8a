# genome/: elements, genomes, decoding to a GRN, GRN dynamics, genetic operators, genome files.
# Knows nothing of physics or experiments; includes only base/.
add_library(animat_genome STATIC
  genome.cc
  genome_element.cc
  genome_file.cc
  genome_operators.cc
  genome_random.cc
  genome_units.cc
  grn_describe.cc
  grn_network.cc
  grn_step.cc
  grn_viability.cc
)
target_link_libraries(animat_genome PUBLIC animat_base Eigen3::Eigen)
# The GRN kernel's column loops are marked `omp simd` (genome/grn_step.cc).
# -fno-trapping-math: GCC if-converts the branch-free tanh only then (it changes no value).
set_source_files_properties(grn_step.cc PROPERTIES COMPILE_OPTIONS "-fopenmp-simd;-fno-trapping-math")
