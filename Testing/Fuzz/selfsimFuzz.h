// SPDX-License-Identifier: GPL-3.0-or-later
// What SelfSim's fuzz targets share (Testing/Fuzz, README "Fuzzing"): each target is a
// libFuzzer entry point, LLVMFuzzerTestOneInput, built either with libFuzzer (preset fuzz, clang)
// or with selfsimFuzzReplay.cxx, which feeds it the seed corpus and the regression inputs (the
// fuzz.* tests of every build). A target must not crash, hang or leak on any input, and checks
// what a reader promises: an error and no output, or a mesh whose cells name existing points.
#ifndef selfsimFuzz_h
#define selfsimFuzz_h

#include <vtkSmartPointer.h>

#include <cstddef>
#include <cstdint>
#include <string>

class vtkPolyData;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace selfsim
{
namespace fuzz
{

/// The input as a file named with suffix (readers choose formats by name) in $TMPDIR or /tmp,
/// unique per process and call; removed again by the destructor.
class InputFile
{
public:
  InputFile(const std::uint8_t* data, std::size_t size, const std::string& suffix);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  const char* Path() const { return this->Name.c_str(); }

private:
  std::string Name;
};

/// VTK's warnings and errors off: bad input is what a fuzzer feeds, and printing them would slow
/// it down tenfold. Call at the start of every input (cheap).
void Quiet();

/// Aborts (a finding) unless the reader's promise holds: with an error code, no points and no
/// cells; without one, every cell's point ids within the points and every coordinate read
/// (NaN allowed only when allowNaN).
void CheckReaderOutput(vtkPolyData* output, unsigned long errorCode, bool allowNaN = true);

/// A small closed triangle mesh (an icosphere of 42 points and 80 faces: Testing/Fuzz/sphere.off),
/// read once.
vtkPolyData* SmallMesh();

/// Reads little-endian values from the input, then zeros once it is used up.
class Bytes
{
public:
  Bytes(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  std::uint8_t Byte();
  std::uint32_t Word();
  double Double();
  bool Empty() const { return this->Offset >= this->Size; }
  /// The rest of the input.
  std::string Rest();

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t Offset = 0;
};

} // namespace fuzz
} // namespace selfsim

#endif
