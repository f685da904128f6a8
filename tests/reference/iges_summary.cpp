// iges-summary FILE: reads an IGES file with OpenCASCADE's reader (the
// test-only reference) and prints what it found, one "name count" a line:
//   entities, bspline_curves, bspline_surfaces, shapes (after transfer).
// Exit 1 when OpenCASCADE cannot read the file. Used by e2e tests that check
// the application's IGES from the shell (tests/e2e/demo_replay_test.sh).
#include <IGESControl_Reader.hxx>
#include <IGESData_IGESEntity.hxx>
#include <IGESData_IGESModel.hxx>
#include <IGESGeom_BSplineCurve.hxx>
#include <IGESGeom_BSplineSurface.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <XSControl_WorkSession.hxx>
#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: iges-summary FILE.igs\n");
    return 2;
  }
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_Printer));  // quiet
  IGESControl_Reader reader;
  if (reader.ReadFile(argv[1]) != IFSelect_RetDone) {
    std::fprintf(stderr, "iges-summary: OpenCASCADE cannot read %s\n", argv[1]);
    return 1;
  }
  Handle(IGESData_IGESModel) model = Handle(IGESData_IGESModel)::DownCast(reader.WS()->Model());
  if (model.IsNull()) {
    std::fprintf(stderr, "iges-summary: %s has no IGES model\n", argv[1]);
    return 1;
  }
  int curves = 0, surfaces = 0;
  for (int i = 1; i <= model->NbEntities(); ++i) {
    Handle(IGESData_IGESEntity) e = model->Entity(i);
    if (!Handle(IGESGeom_BSplineCurve)::DownCast(e).IsNull()) ++curves;
    if (!Handle(IGESGeom_BSplineSurface)::DownCast(e).IsNull()) ++surfaces;
  }
  reader.TransferRoots();
  std::printf("entities %d\nbspline_curves %d\nbspline_surfaces %d\nshapes %d\n", model->NbEntities(), curves,
              surfaces, reader.NbShapes());
  return 0;
}
