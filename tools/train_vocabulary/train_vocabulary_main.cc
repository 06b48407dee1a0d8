// wsdf-train-vocabulary: builds the submaps of CARMEN logs with the front-end, extracts their ORB features
// and trains the bag-of-words vocabulary of relocalisation (core/relocalisation/vocabulary.h); writes the
// vocabulary file (the format is in config/vocabulary/README.md).
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"  // GCC 12 flags CLI11's own string code.
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop

#include "core/relocalisation/vocabulary.h"
#include "daemon/version/build_info.h"
#include "tools/train_vocabulary/submap_descriptor_collector.h"

int main(int argc, char** argv) {
  CLI::App app{"Trains the relocalisation vocabulary from the submaps of CARMEN logs"};
  app.set_version_flag("--version", wsdf::VersionLine("wsdf-train-vocabulary"));
  std::vector<std::string> logs;
  std::string output;
  wsdf::VocabularyOptions vocabulary_options;
  wsdf::SubmapFeatureOptions feature_options;
  int scans_per_submap = 120;
  // The logs are the positional arguments (CLI11's vector<string> option trips GCC 12's -Wnull-dereference).
  app.allow_extras();
  app.add_option("--output", output, "Vocabulary file to write")->required();
  app.add_option("--branching", vocabulary_options.branching, "k of the tree");
  app.add_option("--depth", vocabulary_options.depth, "Depth of the tree");
  app.add_option("--seed", vocabulary_options.seed, "Seed of the k-means++ seeding");
  app.add_option("--max-features", feature_options.max_features, "Features per submap");
  app.add_option("--scans-per-submap", scans_per_submap, "Front-end submap size");
  CLI11_PARSE(app, argc, argv);
  logs = app.remaining();
  if (logs.empty()) {
    std::cerr << "wsdf-train-vocabulary: no log given\n";
    return 2;
  }
  if (const std::string e = vocabulary_options.Validate(); !e.empty()) {
    std::cerr << "wsdf-train-vocabulary: " << e << "\n";
    return 2;
  }
  if (const std::string e = feature_options.Validate(); !e.empty()) {
    std::cerr << "wsdf-train-vocabulary: " << e << "\n";
    return 2;
  }
  wsdf::FrontEndOptions front_end;
  front_end.submaps.scans_per_submap = scans_per_submap;
  std::vector<std::vector<wsdf::OrbDescriptor>> documents;
  std::size_t descriptors = 0;
  for (const std::string& path : logs) {
    wsdf::carmen::CarmenLog log;
    try {
      log = wsdf::carmen::ReadCarmenLog(path);
    } catch (const std::exception& e) {
      std::cerr << "wsdf-train-vocabulary: " << path << ": " << e.what() << "\n";
      return 1;
    }
    const auto submaps = wsdf::FinishedSubmapsOfLog(log, front_end);
    auto log_documents = wsdf::SubmapDescriptors(submaps, feature_options);
    std::size_t log_descriptors = 0;
    for (const auto& d : log_documents) log_descriptors += d.size();
    std::cout << path << ": " << log.scans.size() << " scans, " << submaps.size() << " submaps, "
              << log_descriptors << " descriptors\n";
    descriptors += log_descriptors;
    for (auto& d : log_documents) documents.push_back(std::move(d));
  }
  const auto start = std::chrono::steady_clock::now();
  const wsdf::Vocabulary vocabulary = wsdf::Vocabulary::Train(documents, vocabulary_options);
  const double train_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string bytes = vocabulary.Serialize();
  std::ofstream file(output, std::ios::binary | std::ios::trunc);
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.close();
  if (!file) {
    std::cerr << "wsdf-train-vocabulary: cannot write " << output << "\n";
    return 1;
  }
  std::printf(
      "%zu documents, %zu descriptors -> %zu words (%zu nodes), k=%d depth=%d seed=%llu, %.2f s; "
      "%zu bytes written to %s\n",
      documents.size(), descriptors, vocabulary.num_words(), vocabulary.nodes().size(),
      vocabulary_options.branching, vocabulary_options.depth,
      static_cast<unsigned long long>(vocabulary_options.seed), train_s, bytes.size(), output.c_str());
  return 0;
}
