# vca_common: units, constants, errors, logging, CSV, atomic output,
# progress bar, deterministic parallel loops, the item runner (threads here; MPI in parallel/). Depends on nothing else of vca.
find_package(fmt REQUIRED)
vca_add_module(common
  SOURCES src/error.cpp src/assert.cpp src/log.cpp src/output_dir.cpp src/csv.cpp
          src/progress.cpp src/parallel.cpp src/item_runner.cpp
  PUBLIC_DEPS Eigen3::Eigen fmt::fmt Threads::Threads)
