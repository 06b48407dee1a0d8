#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace wsdf {

/// The outputs of one run, committed all or none: a run that fails leaves no output behind, and a typo in
/// an output path fails before the work starts, not at its end.
///
///   OutputSet outputs;
///   if (!outputs.Add("t.tum", &error) || !outputs.Add("m.pgm", &error)) return 1;   // before the work
///   ... long run ...
///   if (!outputs.Stage("t.tum", text, &error) || !outputs.Stage("m.pgm", pgm, &error) ||
///       !outputs.Commit(&error)) return 1;                                            // all or none
///
/// Add() creates the output's temporary file right away (".NAME.tmpXXXXXX" in the output's directory, so the
/// final rename is atomic), which proves the directory exists and is writable. An output is filled either
/// with Stage() or by a writer of its own that opens StagingPath(). Commit() flushes every temporary to disk
/// and renames it over its output. Until then no output exists; an OutputSet destroyed without a successful
/// Commit() removes every temporary. If a rename fails in Commit() (which Add()'s checks make unlikely), the
/// outputs it already created are removed again (files that existed before keep their new contents). Not
/// thread-safe.
class OutputSet {
 public:
  OutputSet() = default;
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  /// Reserves `path`. False with `*error` when its directory does not exist or is not writable, when it
  /// names a directory, or when it was added already.
  bool Add(const std::filesystem::path& path, std::string* error);
  /// Writes `contents` to the temporary of an added output (replacing what was staged). False with `*error`
  /// on a write failure or when `path` was not added.
  bool Stage(const std::filesystem::path& path, std::string_view contents, std::string* error);
  /// The temporary file of an added output, for writers that open files themselves. The file exists
  /// (empty) until something writes it. Aborts when `path` was not added (a programmer error).
  const std::filesystem::path& StagingPath(const std::filesystem::path& path) const;
  /// Flushes every temporary and renames it over its output, in the order they were added. False with
  /// `*error` when one cannot; then no output of this set is left.
  bool Commit(std::string* error);
  /// Removes every temporary now (the destructor does the same). No output is written.
  void Abort();

  std::size_t size() const { return outputs_.size(); }

 private:
  struct Output {
    std::filesystem::path path;
    std::filesystem::path temporary;
    bool existed = false;  ///< `path` existed when it was added: a failed Commit() must not remove it.
  };
  const Output* Find(const std::filesystem::path& path) const;

  std::vector<Output> outputs_;
};

}  // namespace wsdf
