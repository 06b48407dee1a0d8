#include "daemon/files/vocabulary_file.h"

#include <exception>

#include "daemon/files/text_file_lines.h"

namespace wsdf {

std::shared_ptr<const Vocabulary> LoadVocabularyFile(const std::filesystem::path& file, std::string* error) {
  std::string bytes;
  try {
    bytes = ReadTextFile(file);  // the whole file, as bytes
  } catch (const std::exception& e) {
    *error = e.what();
    return nullptr;
  }
  auto vocabulary = std::make_shared<Vocabulary>();
  std::string parse_error;
  if (!Vocabulary::Parse(bytes, vocabulary.get(), &parse_error)) {
    *error = file.string() + ": " + parse_error;
    return nullptr;
  }
  return vocabulary;
}

}  // namespace wsdf
