// SPDX-License-Identifier: GPL-3.0-or-later
// What the plugin's test and scene programs share: the bundled creature with labels.
#ifndef SelfSimPluginTesting_h
#define SelfSimPluginTesting_h

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <string>

namespace selfsim_plugin_testing
{
// The creature with a cell array Label: a face all of whose points are on finger 1 similar (1),
// on toe 5 dissimilar (2); returns the labeled file.
inline std::string LabeledCreature(const std::string& creature, const std::string& folder)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(creature.c_str());
  reader->Update();
  vtkPolyData* mesh = reader->GetOutput();
  vtkDataArray* part = mesh->GetPointData()->GetArray("Part");
  vtkNew<vtkUnsignedCharArray> label;
  label->SetName("Label");
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    int all1 = 1, all5 = 1;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const double p = part ? part->GetTuple1(ids->GetId(k)) : 0.0;
      all1 &= p == 1.0 ? 1 : 0;
      all5 &= p == 5.0 ? 1 : 0;
    }
    label->InsertNextValue(static_cast<unsigned char>(all1 ? 1 : all5 ? 2 : 0));
  }
  mesh->GetCellData()->AddArray(label);
  const std::string path = folder + "/creature_labeled.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(path.c_str());
  writer->Write();
  return path;
}

} // namespace selfsim_plugin_testing

#endif
