// SPDX-License-Identifier: GPL-3.0-or-later
// The main of a fuzz target built without libFuzzer: feeds it every file given, and every file of
// every folder given (the seed corpus, the regression inputs), as libFuzzer would run them.
#include "selfsimFuzz.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

int main(int argc, char* argv[])
{
  std::vector<std::filesystem::path> inputs;
  for (int a = 1; a < argc; ++a)
  {
    const std::filesystem::path path = argv[a];
    if (std::filesystem::is_directory(path))
    {
      for (const auto& entry : std::filesystem::directory_iterator(path))
      {
        if (entry.is_regular_file())
        {
          inputs.push_back(entry.path());
        }
      }
    }
    else if (std::filesystem::is_regular_file(path))
    {
      inputs.push_back(path);
    }
    else
    {
      std::cerr << "no such input: " << path << "\n";
      return 2;
    }
  }
  for (const auto& input : inputs)
  {
    std::ifstream file(input, std::ios::binary);
    const std::vector<char> bytes(
      (std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::cout << "replayed " << inputs.size() << " inputs\n";
  return inputs.empty() ? 1 : 0;
}
