// libFuzzer target: vtkOFFReader on arbitrary bytes. Any input must give either a mesh whose
// cells index existing points, or an error; never a crash, a hang or unbounded memory.

#include "vtkOFFReader.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{

/// One file per process, rewritten for every input: the reader reads files only.
const std::string& scratchFile()
{
  static const std::string path = []
  {
    char name[] = "/tmp/swm-fuzz-off-XXXXXX";
    const int descriptor = mkstemp(name);
    if (descriptor < 0)
    {
      std::abort();
    }
    close(descriptor);
    return std::string(name);
  }();
  return path;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  vtkObject::GlobalWarningDisplayOff();
  const std::string& path = scratchFile();
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file)
  {
    std::abort();
  }
  std::fwrite(data, 1, size, file);
  std::fclose(file);

  vtkNew<vtkOFFReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* mesh = reader->GetOutput();
  const vtkIdType points = mesh->GetNumberOfPoints();
  auto cells = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType count;
    const vtkIdType* ids;
    cells->GetCurrentCell(count, ids);
    for (vtkIdType k = 0; k < count; ++k)
    {
      if (ids[k] < 0 || ids[k] >= points)
      {
        std::abort(); // a cell that points outside the mesh is a reader bug
      }
    }
  }
  return 0;
}
