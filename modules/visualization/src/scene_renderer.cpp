#include <pcl/kinematics/visualization/scene_renderer.h>

#include <pcl/kinematics/common/exceptions.h>

#include <vtkActor.h>
#include <vtkAutoInit.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <Eigen/Geometry>

#include <X11/Xlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <system_error>
#include <unistd.h>

// The OpenGL2 factory overrides of vtkRenderWindow, vtkRenderer, vtkPolyDataMapper, ...:
// without them vtkRenderWindow::New() has no concrete class to return.
VTK_MODULE_INIT (vtkRenderingOpenGL2);

namespace pcl {
namespace kinematics {
namespace visualization {

namespace {

/** A mesh as added: plain data, turned into VTK objects at render time only. */
struct MeshItem
{
  TriangleMesh mesh;
  VertexColors colors;  // one row per vertex, or a single row for the whole mesh
  double opacity = 1.0;
};

/** A skeleton frame as added: the known joints and the bones between two known joints. */
struct SkeletonItem
{
  std::vector<Eigen::Vector3d> joints;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> bones;
  SkeletonStyle style;
};

}  // namespace

/** The copies of what was added. */
struct SceneRenderer::Scene
{
  std::vector<MeshItem> meshes;
  std::vector<SkeletonItem> skeletons;
};

namespace {

constexpr int kMinImageSize = 16;
constexpr int kMaxImageSize = 8192;

bool
isUnitColor (const Eigen::Vector3d& color)
{
  return color.allFinite () && (color.array () >= 0.0).all () && (color.array () <= 1.0).all ();
}

void
checkColor (const Eigen::Vector3d& color, const std::string& what)
{
  if (!isUnitColor (color))
    throw KinematicsException (what + " must have RGB components in [0, 1]");
}

void
checkOpacity (double opacity)
{
  if (!(opacity > 0.0 && opacity <= 1.0))
    throw KinematicsException ("opacity " + std::to_string (opacity) + " is outside (0, 1]");
}

void
checkMesh (const TriangleMesh& mesh)
{
  if (mesh.faceCount () == 0)
    throw KinematicsException ("cannot render a mesh without faces (" +
                               std::to_string (mesh.vertexCount ()) + " vertices)");
}

Eigen::Vector3d
checkedUnit (const Eigen::Vector3d& v, const std::string& what)
{
  const double norm = v.norm ();
  if (!v.allFinite () || !(norm > 0.0))
    throw KinematicsException (what + " must be a finite non-zero vector");
  return v / norm;
}

/** HSV with s, v in [0, 1] and hue in turns to RGB. */
Eigen::Vector3d
hsvToRgb (double hue, double saturation, double value)
{
  const double h = 6.0 * (hue - std::floor (hue));
  const int sector = std::min (5, static_cast<int> (h));
  const double f = h - sector;
  const double p = value * (1.0 - saturation);
  const double q = value * (1.0 - saturation * f);
  const double t = value * (1.0 - saturation * (1.0 - f));
  switch (sector)
  {
    case 0: return {value, t, p};
    case 1: return {q, value, p};
    case 2: return {p, value, t};
    case 3: return {p, q, value};
    case 4: return {t, p, value};
    default: return {value, p, q};
  }
}

/** Error and warning events of the VTK objects of one render, collected instead of printed
  * (the library never prints) and turned into an exception afterwards.
  */
class VtkErrorCollector
{
public:
  VtkErrorCollector ()
  {
    callback_->SetClientData (this);
    callback_->SetCallback (&VtkErrorCollector::onEvent);
  }

  void
  watch (vtkObject* object)
  {
    object->AddObserver (vtkCommand::ErrorEvent, callback_);
    object->AddObserver (vtkCommand::WarningEvent, callback_);
  }

  void
  throwIfFailed (const std::string& path) const
  {
    if (!error_.empty ())
      throw KinematicsException ("VTK: " + error_, path);
  }

private:
  static void
  onEvent (vtkObject*, unsigned long event, void* client_data, void* call_data)
  {
    auto* self = static_cast<VtkErrorCollector*> (client_data);
    if (event != vtkCommand::ErrorEvent || !self->error_.empty ())
      return;
    std::string message = call_data ? static_cast<const char*> (call_data) : "unknown error";
    while (!message.empty () && (message.back () == '\n' || message.back () == ' '))
      message.pop_back ();
    // VTK's messages start with the source location; keep the last line, the reason.
    const std::size_t last_break = message.find_last_of ('\n');
    self->error_ = last_break == std::string::npos ? message : message.substr (last_break + 1);
  }

  vtkNew<vtkCallbackCommand> callback_;
  std::string error_;
};

/** The X display a render window of this VTK build needs, opened by us so that a missing X
  * server is an answer rather than VTK's abort(). Holds nothing for builds that render
  * without X (EGL, OSMesa).
  */
class DisplayConnection
{
public:
  DisplayConnection ()
  {
    vtkNew<vtkRenderWindow> probe;
    needs_x_ = std::strcmp (probe->GetClassName (), "vtkXOpenGLRenderWindow") == 0;
    if (!needs_x_)
      return;
    const char* name = std::getenv ("DISPLAY");
    if (name == nullptr || *name == '\0')
    {
      reason_ = "no X display (DISPLAY is not set) and this VTK build renders through X11 only "
                "(run under xvfb-run)";
      return;
    }
    display_ = XOpenDisplay (nullptr);
    if (display_ == nullptr)
      reason_ = std::string ("cannot open the X display '") + name + "' (run under xvfb-run)";
  }

  ~DisplayConnection ()
  {
    if (display_ != nullptr)
      XCloseDisplay (display_);
  }

  DisplayConnection (const DisplayConnection&) = delete;
  DisplayConnection&
  operator= (const DisplayConnection&) = delete;

  bool
  usable () const { return reason_.empty (); }

  const std::string&
  reason () const { return reason_; }

  /** Hands the display to \a window, which then does not close it. */
  void
  attach (vtkRenderWindow* window) const
  {
    if (display_ != nullptr)
      window->SetDisplayId (display_);
  }

private:
  bool needs_x_ = false;
  Display* display_ = nullptr;
  std::string reason_;
};

vtkSmartPointer<vtkRenderWindow>
makeOffscreenWindow (const DisplayConnection& display, int width, int height)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New ();
  display.attach (window);
  window->SetOffScreenRendering (1);
  window->SetShowWindow (false);
  window->SetSize (width, height);
  // Depth peeling (order-independent transparency) needs alpha planes and no multisampling.
  window->SetAlphaBitPlanes (1);
  window->SetMultiSamples (0);
  return window;
}

/** Unsigned-char RGB per vertex; a single colour row is repeated for every vertex. */
vtkSmartPointer<vtkUnsignedCharArray>
toVtkColors (const VertexColors& colors, int vertex_count)
{
  auto array = vtkSmartPointer<vtkUnsignedCharArray>::New ();
  array->SetName ("colors");
  array->SetNumberOfComponents (3);
  array->SetNumberOfTuples (vertex_count);
  for (int v = 0; v < vertex_count; ++v)
  {
    const int row = colors.rows () == 1 ? 0 : v;
    for (int c = 0; c < 3; ++c)
      array->SetTypedComponent (v, c, static_cast<unsigned char> (std::lround (255.0 * colors (row, c))));
  }
  return array;
}

vtkSmartPointer<vtkPolyData>
toPolyData (const TriangleMesh& mesh, const VertexColors& colors)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble ();
  points->SetNumberOfPoints (mesh.vertexCount ());
  for (int v = 0; v < mesh.vertexCount (); ++v)
    points->SetPoint (v, mesh.vertices () (v, 0), mesh.vertices () (v, 1), mesh.vertices () (v, 2));

  vtkNew<vtkCellArray> triangles;
  triangles->AllocateExact (mesh.faceCount (), 3 * mesh.faceCount ());
  for (int f = 0; f < mesh.faceCount (); ++f)
  {
    const vtkIdType corners[3] = {mesh.faces () (f, 0), mesh.faces () (f, 1), mesh.faces () (f, 2)};
    triangles->InsertNextCell (3, corners);
  }

  // The mesh's own area-weighted normals give smooth shading without a normals filter.
  vtkNew<vtkDoubleArray> normals;
  normals->SetName ("normals");
  normals->SetNumberOfComponents (3);
  normals->SetNumberOfTuples (mesh.vertexCount ());
  const Vertices& vertex_normals = mesh.vertexNormals ();
  for (int v = 0; v < mesh.vertexCount (); ++v)
    normals->SetTuple3 (v, vertex_normals (v, 0), vertex_normals (v, 1), vertex_normals (v, 2));

  auto poly = vtkSmartPointer<vtkPolyData>::New ();
  poly->SetPoints (points);
  poly->SetPolys (triangles);
  poly->GetPointData ()->SetNormals (normals);
  poly->GetPointData ()->SetScalars (toVtkColors (colors, mesh.vertexCount ()));
  return poly;
}

vtkSmartPointer<vtkActor>
meshActor (const MeshItem& item)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData (toPolyData (item.mesh, item.colors));
  mapper->SetScalarModeToUsePointData ();
  mapper->SetColorModeToDirectScalars ();
  mapper->ScalarVisibilityOn ();
  auto actor = vtkSmartPointer<vtkActor>::New ();
  actor->SetMapper (mapper);
  actor->GetProperty ()->SetOpacity (item.opacity);
  actor->GetProperty ()->SetSpecular (0.15);
  actor->GetProperty ()->SetSpecularPower (20.0);
  // A semi-transparent surface shows its back faces too; an opaque one hides them anyway.
  actor->GetProperty ()->BackfaceCullingOff ();
  return actor;
}

vtkSmartPointer<vtkActor>
solidActor (vtkAlgorithm* source, const Eigen::Vector3d& color)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection (source->GetOutputPort ());
  mapper->ScalarVisibilityOff ();
  auto actor = vtkSmartPointer<vtkActor>::New ();
  actor->SetMapper (mapper);
  actor->GetProperty ()->SetColor (color.x (), color.y (), color.z ());
  actor->GetProperty ()->SetSpecular (0.3);
  actor->GetProperty ()->SetSpecularPower (30.0);
  return actor;
}

/** Spheres at the joints (one glyph filter) and tubes along the bones (one tube filter). */
std::vector<vtkSmartPointer<vtkActor>>
skeletonActors (const SkeletonItem& item, double scene_diagonal)
{
  const double joint_radius =
      item.style.joint_radius > 0.0 ? item.style.joint_radius : 0.015 * scene_diagonal;
  const double bone_radius =
      item.style.bone_radius > 0.0 ? item.style.bone_radius : 0.006 * scene_diagonal;
  std::vector<vtkSmartPointer<vtkActor>> actors;

  if (!item.joints.empty ())
  {
    vtkNew<vtkPoints> centres;
    for (const Eigen::Vector3d& joint : item.joints)
      centres->InsertNextPoint (joint.x (), joint.y (), joint.z ());
    vtkNew<vtkPolyData> joints;
    joints->SetPoints (centres);
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius (joint_radius);
    sphere->SetThetaResolution (20);
    sphere->SetPhiResolution (14);
    vtkNew<vtkGlyph3D> glyphs;
    glyphs->SetInputData (joints);
    glyphs->SetSourceConnection (sphere->GetOutputPort ());
    glyphs->ScalingOff ();
    glyphs->OrientOff ();
    actors.push_back (solidActor (glyphs, item.style.joint_color));
  }

  if (!item.bones.empty ())
  {
    vtkNew<vtkPoints> ends;
    vtkNew<vtkCellArray> lines;
    for (const auto& bone : item.bones)
    {
      const vtkIdType a = ends->InsertNextPoint (bone.first.x (), bone.first.y (), bone.first.z ());
      const vtkIdType b = ends->InsertNextPoint (bone.second.x (), bone.second.y (), bone.second.z ());
      const vtkIdType segment[2] = {a, b};
      lines->InsertNextCell (2, segment);
    }
    vtkNew<vtkPolyData> bones;
    bones->SetPoints (ends);
    bones->SetLines (lines);
    vtkNew<vtkTubeFilter> tubes;
    tubes->SetInputData (bones);
    tubes->SetRadius (bone_radius);
    tubes->SetNumberOfSides (16);
    tubes->CappingOn ();
    actors.push_back (solidActor (tubes, item.style.bone_color));
  }
  return actors;
}

/** Bounds of every mesh vertex and joint, as (min, max). */
std::pair<Eigen::Vector3d, Eigen::Vector3d>
sceneBounds (const std::vector<MeshItem>& meshes, const std::vector<SkeletonItem>& skeletons)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant (std::numeric_limits<double>::infinity ());
  Eigen::Vector3d hi = -lo;
  for (const auto& item : meshes)
  {
    lo = lo.cwiseMin (item.mesh.boundingBoxMin ());
    hi = hi.cwiseMax (item.mesh.boundingBoxMax ());
  }
  for (const auto& item : skeletons)
    for (const Eigen::Vector3d& joint : item.joints)
    {
      lo = lo.cwiseMin (joint);
      hi = hi.cwiseMax (joint);
    }
  return {lo, hi};
}

/** Every point the picture must show: the mesh vertices and the joints. */
std::vector<Eigen::Vector3d>
scenePoints (const std::vector<MeshItem>& meshes, const std::vector<SkeletonItem>& skeletons)
{
  std::vector<Eigen::Vector3d> points;
  for (const auto& item : meshes)
    for (int v = 0; v < item.mesh.vertexCount (); ++v)
      points.push_back (item.mesh.vertex (v));
  for (const auto& item : skeletons)
    points.insert (points.end (), item.joints.begin (), item.joints.end ());
  return points;
}

/** Looks along \a direction at the centre of the bounding box [lo, hi] from the nearest
  * distance at which every one of \a points projects inside the picture, with a 5% margin.
  * A point at offsets (x, y) across and z along the view from the centre is inside when
  * |y| <= (d + z) tan(angle / 2) and |x| <= (d + z) tan(angle / 2) aspect. VTK's ResetCamera
  * fits the bounding sphere instead, which leaves a tall or flat body small.
  */
void
placeCamera (vtkCamera& camera, const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& lo,
             const Eigen::Vector3d& hi, const Eigen::Vector3d& direction, const Eigen::Vector3d& up_hint,
             double aspect, double zoom)
{
  const Eigen::Vector3d right = direction.cross (up_hint).normalized ();
  const Eigen::Vector3d up = right.cross (direction);
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  const double view_angle = 30.0;  // degrees, vertical (VTK's default)
  const double pi = 3.14159265358979323846;
  const double tan_half = std::tan (0.5 * view_angle * pi / 180.0) * zoom / 1.05;
  const double scale = std::max ((hi - lo).norm (), 1e-9);
  double distance = 0.0;
  for (const Eigen::Vector3d& p : points)
  {
    const Eigen::Vector3d offset = p - centre;
    const double z = offset.dot (direction);
    // Never closer than just in front of the nearest point.
    distance = std::max ({distance, 1e-3 * scale - z,
                          std::abs (offset.dot (up)) / tan_half - z,
                          std::abs (offset.dot (right)) / (tan_half * aspect) - z});
  }
  distance = std::max (distance, 1e-3 * scale);
  const Eigen::Vector3d eye = centre - distance * direction;
  camera.SetViewAngle (view_angle);
  camera.SetFocalPoint (centre.x (), centre.y (), centre.z ());
  camera.SetPosition (eye.x (), eye.y (), eye.z ());
  camera.SetViewUp (up.x (), up.y (), up.z ());
}

void
checkSize (int width, int height)
{
  if (width < kMinImageSize || width > kMaxImageSize || height < kMinImageSize ||
      height > kMaxImageSize)
    throw KinematicsException ("image size " + std::to_string (width) + "x" + std::to_string (height) +
                               " is outside [" + std::to_string (kMinImageSize) + ", " +
                               std::to_string (kMaxImageSize) + "] per side");
}

/** A name beside \a path for the file being written, unique to this process. */
std::filesystem::path
temporaryBeside (const std::filesystem::path& path)
{
  std::filesystem::path temp = path;
  temp += ".tmp" + std::to_string (::getpid ()) + ".png";
  return temp;
}

}  // namespace

SceneRenderer::SceneRenderer ()
  : scene_ (std::make_unique<Scene> ())
  , view_direction_ (0.0, 0.0, -1.0)
  , view_up_ (0.0, 1.0, 0.0)
  , background_ (1.0, 1.0, 1.0)
{
}

SceneRenderer::~SceneRenderer () = default;

SceneRenderer::SceneRenderer (const SceneRenderer& other)
  : scene_ (std::make_unique<Scene> (*other.scene_))
  , view_direction_ (other.view_direction_)
  , view_up_ (other.view_up_)
  , zoom_ (other.zoom_)
  , background_ (other.background_)
{
}

SceneRenderer&
SceneRenderer::operator= (const SceneRenderer& other)
{
  if (this != &other)
    *this = SceneRenderer (other);
  return *this;
}

SceneRenderer::SceneRenderer (SceneRenderer&& other) noexcept = default;

SceneRenderer&
SceneRenderer::operator= (SceneRenderer&& other) noexcept = default;

bool
SceneRenderer::isRenderingAvailable (std::string* reason)
{
  const DisplayConnection display;
  if (!display.usable ())
  {
    if (reason)
      *reason = display.reason ();
    return false;
  }
  vtkSmartPointer<vtkRenderWindow> window = makeOffscreenWindow (display, kMinImageSize, kMinImageSize);
  VtkErrorCollector errors;
  errors.watch (window);
  // Creates a throw-away context and checks for OpenGL 3.2, what VTK's OpenGL2 backend needs.
  const bool supported = window->SupportsOpenGL () != 0;
  if (!supported && reason)
    *reason = "the display has no OpenGL 3.2 context for VTK";
  return supported;
}

Eigen::Vector3d
SceneRenderer::labelColor (int label)
{
  if (label < 0)
    return {0.6, 0.6, 0.6};
  // Hand-picked hues far apart in lightness and hue (after Kelly's colours of maximum
  // contrast, without greys so that "undefined" stays unmistakable).
  static const std::array<std::array<unsigned char, 3>, 20> palette = {{
      {230, 25, 75},   {60, 180, 75},  {0, 130, 200},  {255, 225, 25}, {245, 130, 48},
      {145, 30, 180},  {70, 240, 240}, {240, 50, 230}, {210, 245, 60}, {250, 190, 212},
      {0, 128, 128},   {220, 190, 255}, {170, 110, 40}, {255, 250, 200}, {128, 0, 0},
      {170, 255, 195}, {128, 128, 0},  {255, 215, 180}, {0, 0, 128},   {40, 40, 40}}};
  if (label < static_cast<int> (palette.size ()))
  {
    const auto& c = palette[static_cast<std::size_t> (label)];
    return Eigen::Vector3d (c[0], c[1], c[2]) / 255.0;
  }
  // Golden-ratio hue steps never repeat a hue; cycling value and saturation as well keeps
  // consecutive labels (often neighbouring parts) far apart.
  const double golden = 0.618033988749895;
  const double hue = std::fmod (0.13 + golden * label, 1.0);
  static const std::array<double, 3> values = {0.95, 0.75, 0.55};
  static const std::array<double, 2> saturations = {0.9, 0.6};
  return hsvToRgb (hue, saturations[static_cast<std::size_t> ((label / 3) % 2)],
                   values[static_cast<std::size_t> (label % 3)]);
}

void
SceneRenderer::addMesh (const TriangleMesh& mesh, const Eigen::Vector3d& color, double opacity)
{
  checkMesh (mesh);
  checkColor (color, "mesh colour");
  checkOpacity (opacity);
  scene_->meshes.push_back ({mesh, color.transpose (), opacity});
}

void
SceneRenderer::addMesh (const TriangleMesh& mesh, const VertexColors& colors, double opacity)
{
  checkMesh (mesh);
  if (colors.rows () != mesh.vertexCount ())
    throw KinematicsException (std::to_string (colors.rows ()) + " vertex colours for a mesh of " +
                               std::to_string (mesh.vertexCount ()) + " vertices");
  for (int v = 0; v < colors.rows (); ++v)
    if (!isUnitColor (colors.row (v).transpose ()))
      throw KinematicsException ("vertex " + std::to_string (v) +
                                 " has a colour with a component outside [0, 1]");
  checkOpacity (opacity);
  scene_->meshes.push_back ({mesh, colors, opacity});
}

void
SceneRenderer::addLabeledMesh (const TriangleMesh& mesh, const std::vector<int>& labels,
                               double opacity)
{
  checkMesh (mesh);
  if (static_cast<int> (labels.size ()) != mesh.vertexCount ())
    throw KinematicsException (std::to_string (labels.size ()) + " labels for a mesh of " +
                               std::to_string (mesh.vertexCount ()) + " vertices");
  checkOpacity (opacity);
  VertexColors colors (mesh.vertexCount (), 3);
  for (int v = 0; v < mesh.vertexCount (); ++v)
    colors.row (v) = labelColor (labels[static_cast<std::size_t> (v)]).transpose ();
  scene_->meshes.push_back ({mesh, std::move (colors), opacity});
}

void
SceneRenderer::addSkeleton (const std::vector<Skeleton::Position>& positions,
                            const std::vector<SkeletonBone>& bones, const SkeletonStyle& style)
{
  if (!(style.joint_radius >= 0.0) || !(style.bone_radius >= 0.0) ||
      !std::isfinite (style.joint_radius) || !std::isfinite (style.bone_radius))
    throw KinematicsException ("skeleton radii must be finite and not negative");
  checkColor (style.joint_color, "joint colour");
  checkColor (style.bone_color, "bone colour");
  SkeletonItem item;
  item.style = style;
  for (std::size_t j = 0; j < positions.size (); ++j)
    if (positions[j])
    {
      if (!positions[j]->allFinite ())
        throw KinematicsException ("joint " + std::to_string (j) + " has a non-finite position");
      item.joints.push_back (*positions[j]);
    }
  const int joint_count = static_cast<int> (positions.size ());
  for (std::size_t b = 0; b < bones.size (); ++b)
  {
    const SkeletonBone& bone = bones[b];
    if (bone.parent < 0 || bone.parent >= joint_count || bone.child < 0 || bone.child >= joint_count)
      throw KinematicsException ("bone " + std::to_string (b) + " links joints " +
                                 std::to_string (bone.parent) + " and " + std::to_string (bone.child) +
                                 " of a skeleton with " + std::to_string (joint_count) + " joints");
    const Skeleton::Position& a = positions[static_cast<std::size_t> (bone.parent)];
    const Skeleton::Position& c = positions[static_cast<std::size_t> (bone.child)];
    if (a && c)
      item.bones.emplace_back (*a, *c);
  }
  scene_->skeletons.push_back (std::move (item));
}

void
SceneRenderer::addSkeleton (const Skeleton& skeleton, int frame, const SkeletonStyle& style)
{
  if (frame < 0 || frame >= skeleton.frameCount ())
    throw KinematicsException ("frame " + std::to_string (frame) + " is not a frame of a skeleton with " +
                               std::to_string (skeleton.frameCount ()) + " frames");
  addSkeleton (skeleton.positions[static_cast<std::size_t> (frame)], skeleton.bones, style);
}

void
SceneRenderer::clear ()
{
  scene_->meshes.clear ();
  scene_->skeletons.clear ();
}

int
SceneRenderer::meshCount () const
{
  return static_cast<int> (scene_->meshes.size ());
}

int
SceneRenderer::skeletonCount () const
{
  return static_cast<int> (scene_->skeletons.size ());
}

void
SceneRenderer::setCamera (const Eigen::Vector3d& view_direction, const Eigen::Vector3d& view_up)
{
  const Eigen::Vector3d direction = checkedUnit (view_direction, "view direction");
  const Eigen::Vector3d up = checkedUnit (view_up, "view up");
  if (direction.cross (up).norm () < 1e-6)
    throw KinematicsException ("view direction and view up are parallel");
  view_direction_ = direction;
  view_up_ = up;
}

void
SceneRenderer::setZoom (double zoom)
{
  if (!(zoom > 0.0) || !std::isfinite (zoom))
    throw KinematicsException ("zoom " + std::to_string (zoom) + " must be positive and finite");
  zoom_ = zoom;
}

void
SceneRenderer::setBackgroundColor (const Eigen::Vector3d& color)
{
  checkColor (color, "background colour");
  background_ = color;
}

void
SceneRenderer::renderToPng (const std::string& path, int width, int height) const
{
  checkSize (width, height);
  if (scene_->meshes.empty () && scene_->skeletons.empty ())
    throw KinematicsException ("nothing to render: add a mesh or a skeleton first", path);
  const auto [lo, hi] = sceneBounds (scene_->meshes, scene_->skeletons);
  if (!lo.allFinite () || !hi.allFinite ())
    throw KinematicsException ("nothing to render: the skeletons have no known joint", path);
  const std::filesystem::path target (path);
  const std::filesystem::path folder = target.has_parent_path () ? target.parent_path () : ".";
  if (!std::filesystem::is_directory (folder))
    throw KinematicsException ("the folder " + folder.string () + " does not exist", path);

  const DisplayConnection display;
  if (!display.usable ())
    throw KinematicsException ("cannot render: " + display.reason (), path);

  VtkErrorCollector errors;
  vtkSmartPointer<vtkRenderWindow> window = makeOffscreenWindow (display, width, height);
  errors.watch (window);
  if (!window->SupportsOpenGL ())
  {
    errors.throwIfFailed (path);
    throw KinematicsException ("cannot render: the display has no OpenGL 3.2 context for VTK", path);
  }

  vtkNew<vtkRenderer> renderer;
  errors.watch (renderer);
  renderer->SetBackground (background_.x (), background_.y (), background_.z ());
  renderer->SetUseDepthPeeling (1);
  renderer->SetMaximumNumberOfPeels (12);
  renderer->SetOcclusionRatio (0.0);
  window->AddRenderer (renderer);

  const double diagonal = (hi - lo).norm ();
  for (const MeshItem& item : scene_->meshes)
    renderer->AddActor (meshActor (item));
  for (const SkeletonItem& item : scene_->skeletons)
    for (const vtkSmartPointer<vtkActor>& actor : skeletonActors (item, diagonal))
      renderer->AddActor (actor);

  placeCamera (*renderer->GetActiveCamera (), scenePoints (scene_->meshes, scene_->skeletons), lo, hi,
               view_direction_, view_up_,
               static_cast<double> (width) / height, zoom_);
  renderer->ResetCameraClippingRange ();

  window->Render ();
  errors.throwIfFailed (path);

  vtkNew<vtkWindowToImageFilter> grab;
  errors.watch (grab);
  grab->SetInput (window);
  grab->SetInputBufferTypeToRGB ();
  grab->ReadFrontBufferOff ();
  grab->Update ();
  errors.throwIfFailed (path);

  const std::filesystem::path temp = temporaryBeside (target);
  vtkNew<vtkPNGWriter> writer;
  errors.watch (writer);
  writer->SetFileName (temp.string ().c_str ());
  writer->SetInputConnection (grab->GetOutputPort ());
  writer->Write ();
  std::error_code ignored;
  if (writer->GetErrorCode () != 0 || !std::filesystem::is_regular_file (temp))
  {
    std::filesystem::remove (temp, ignored);
    errors.throwIfFailed (path);
    throw KinematicsException ("cannot write the PNG file", path);
  }
  std::error_code rename_error;
  std::filesystem::rename (temp, target, rename_error);
  if (rename_error)
  {
    std::filesystem::remove (temp, ignored);
    throw KinematicsException ("cannot rename the PNG into place: " + rename_error.message (), path);
  }
}

}  // namespace visualization
}  // namespace kinematics
}  // namespace pcl
