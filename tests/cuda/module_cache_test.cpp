// The module cache: a second compile of the same kernel is a hit and runs no NVRTC; changing
// any compile option is a miss; --no-cache neither reads nor writes; a damaged file is a miss.
#include <gtest/gtest.h>

#include <fstream>

#include "cuda_path/kernel_source.h"
#include "cuda_path/module_cache.h"
#include "cuda_path/nvrtc_compiler.h"
#include "cuda_test_support.h"

namespace isotrace::cuda {
namespace {

size_t files_in(const std::filesystem::path& dir) {
  if (!std::filesystem::exists(dir)) return 0;
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(ModuleCache, SecondCompileHitsAndAnOptionChangeMisses) {
  cuda_test::ScratchDir dir;
  const KernelSource source =
      generate_kernel_source(cuda_test::plan_of("scenes/examples/sphere-implicit.toml"));
  CompileOptions options;
  options.cache_dir = dir.path();

  const int n0 = nvrtc_compile_count();
  const CompiledKernel first = compile_kernel(source, options);
  EXPECT_FALSE(first.from_cache);
  EXPECT_EQ(nvrtc_compile_count(), n0 + 1);
  EXPECT_TRUE(std::filesystem::exists(ModuleCache(dir.path()).file_for(first.cache_key)));
  // The module and ptxas's report of it, and no temporary file left behind.
  EXPECT_EQ(files_in(dir.path()), 2u);

  const CompiledKernel second = compile_kernel(source, options);
  EXPECT_TRUE(second.from_cache);
  EXPECT_EQ(nvrtc_compile_count(), n0 + 1) << "a hit must not run NVRTC";
  EXPECT_EQ(second.cubin, first.cubin);
  // A hit compiles nothing, so its registers and spills come from the report kept beside it.
  ASSERT_TRUE(first.resources && second.resources);
  EXPECT_EQ(second.resources->registers, first.resources->registers);
  EXPECT_EQ(second.resources->stack_bytes, first.resources->stack_bytes);

  CompileOptions no_lines = options;
  no_lines.line_info = false;
  const CompiledKernel third = compile_kernel(source, no_lines);
  EXPECT_FALSE(third.from_cache);
  EXPECT_EQ(nvrtc_compile_count(), n0 + 2);
  EXPECT_NE(third.cache_key, first.cache_key);
  EXPECT_EQ(files_in(dir.path()), 4u);

  // Every other option and the architecture are in the key too (checked without compiling).
  CompileOptions fast = options, other_arch = options;
  fast.math = codegen::CudaMath::fast;
  other_arch.arch = "sm_80";
  EXPECT_NE(cache_key(source, fast), first.cache_key);
  EXPECT_NE(cache_key(source, other_arch), first.cache_key);
  EXPECT_NE(cache_key(source, fast), cache_key(source, other_arch));
  // And the precision, even for the very same text (a double kernel's text differs anyway).
  KernelSource as_double = source;
  as_double.precision = codegen::Precision::f64;
  EXPECT_NE(cache_key(as_double, options), first.cache_key);
}

TEST(ModuleCache, NoCacheNeitherReadsNorWrites) {
  cuda_test::ScratchDir dir;
  const KernelSource source =
      generate_kernel_source(cuda_test::plan_of("scenes/examples/sphere-implicit.toml"));
  CompileOptions options;
  options.cache_dir = dir.path() / "cache";
  options.no_cache = true;
  // A planted module under the key must not be read.
  const std::string key = cache_key(source, options);
  std::vector<char> planted = {0x7f, 'E', 'L', 'F', 'p', 'l', 'a', 'n', 't'};
  ASSERT_TRUE(ModuleCache(options.cache_dir).store(key, planted));
  const int n0 = nvrtc_compile_count();
  const CompiledKernel k = compile_kernel(source, options);
  EXPECT_FALSE(k.from_cache);
  EXPECT_EQ(nvrtc_compile_count(), n0 + 1);
  EXPECT_NE(k.cubin, planted);
  EXPECT_EQ(*ModuleCache(options.cache_dir).load(key), planted) << "--no-cache wrote the cache";
}

TEST(ModuleCache, DamagedOrForeignFileIsAMiss) {
  cuda_test::ScratchDir dir;
  const ModuleCache cache(dir.path());
  std::ofstream(cache.file_for("abc"), std::ios::binary) << "not an ELF file";
  EXPECT_FALSE(cache.load("abc").has_value());
  std::ofstream(cache.file_for("empty"), std::ios::binary).flush();
  EXPECT_FALSE(cache.load("empty").has_value());
  EXPECT_FALSE(cache.load("missing").has_value());
}

TEST(ModuleCache, StoreIntoAnUnwritablePlaceFailsQuietly) {
  cuda_test::ScratchDir dir;
  const std::filesystem::path file = dir.path() / "a-file";
  std::ofstream(file) << "x";
  // A folder cannot be made below a regular file.
  EXPECT_FALSE(ModuleCache(file / "sub").store("k", {0x7f, 'E', 'L', 'F'}));
}

TEST(ModuleCache, DefaultFolderFollowsXdgCacheHome) {
  const char* saved_iso = std::getenv("ISOTRACE_CACHE_DIR");
  const char* saved_xdg = std::getenv("XDG_CACHE_HOME");
  const std::string iso = saved_iso ? saved_iso : "", xdg = saved_xdg ? saved_xdg : "";
  unsetenv("ISOTRACE_CACHE_DIR");
  setenv("XDG_CACHE_HOME", "/somewhere/cache", 1);
  EXPECT_EQ(ModuleCache::default_directory(),
            std::filesystem::path("/somewhere/cache/isotrace/cuda"));
  setenv("ISOTRACE_CACHE_DIR", "/elsewhere", 1);
  EXPECT_EQ(ModuleCache::default_directory(), std::filesystem::path("/elsewhere"));
  if (saved_iso)
    setenv("ISOTRACE_CACHE_DIR", iso.c_str(), 1);
  else
    unsetenv("ISOTRACE_CACHE_DIR");
  if (saved_xdg)
    setenv("XDG_CACHE_HOME", xdg.c_str(), 1);
  else
    unsetenv("XDG_CACHE_HOME");
}

TEST(ContentHash, LengthPrefixKeepsSplitPointsApart) {
  EXPECT_NE(content_hash({"ab", "c"}), content_hash({"a", "bc"}));
  EXPECT_EQ(content_hash({"ab", "c"}), content_hash({"ab", "c"}));
  EXPECT_EQ(content_hash({}).size(), 32u);
}

}  // namespace
}  // namespace isotrace::cuda
