// SPDX-License-Identifier: GPL-3.0-or-later
// Reads a mesh and prints its genus with an installed SelfSim.
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkMeshReader.h>
#include <vtkMeshValidator.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: consumer MESH\n";
    return 2;
  }
  vtkNew<vtkMeshReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkMeshValidator> validator;
  validator->SetInputConnection(reader->GetOutputPort());
  validator->Update();
  if (validator->GetErrorCode() != 0)
  {
    return 1;
  }
  std::cout << "genus " << validator->GetOutput()->GetFieldData()->GetArray("Genus")->GetTuple1(0)
            << "\n";
  return 0;
}
