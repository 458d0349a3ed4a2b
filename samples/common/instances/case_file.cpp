// samples/common/instances/ (see kernels.cpp): the case file's non-template functions (reading,
// validation, overrides, writing; toml++), compiled once for the programs that read case files.
#include <tdflutter/case_file/case_file.hpp>
#include <tdflutter/case_file/run.hpp>
#include <tdflutter/case_file/write.hpp>
