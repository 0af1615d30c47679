// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkOFFWriter
 * @brief   Writes the polygons and triangle strips of a vtkPolyData as ASCII OFF.
 *
 * Points are written with 17 significant digits (exact round trip of doubles); strips are
 * written as triangles; vertices and lines are skipped. No attributes are written.
 *
 * @sa vtkOFFReader vtkMeshWriter
 */
#ifndef vtkOFFWriter_h
#define vtkOFFWriter_h

#include "SelfSimMeshModule.h"

#include <vtkWriter.h>

class vtkPolyData;

class SELFSIMMESH_EXPORT vtkOFFWriter : public vtkWriter
{
public:
  static vtkOFFWriter* New();
  vtkTypeMacro(vtkOFFWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write. Default: none.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  vtkPolyData* GetInput();

protected:
  vtkOFFWriter();
  ~vtkOFFWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;

private:
  vtkOFFWriter(const vtkOFFWriter&) = delete;
  void operator=(const vtkOFFWriter&) = delete;
};

#endif
