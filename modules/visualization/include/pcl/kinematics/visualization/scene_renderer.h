#pragma once

#include <pcl/kinematics/common/skeleton.h>
#include <pcl/kinematics/common/triangle_mesh.h>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace visualization {

/** \brief Row-major N x 3 array of RGB colours in [0, 1], one row per vertex. */
using VertexColors = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/** \brief How addSkeleton() draws joints (spheres) and bones (tubes). */
struct SkeletonStyle
{
  /** \brief Sphere radius in scene units; 0 = 1.5% of the scene's bounding-box diagonal. */
  double joint_radius = 0.0;
  /** \brief Tube radius in scene units; 0 = 0.6% of the scene's bounding-box diagonal. */
  double bone_radius = 0.0;
  /** \brief Colour of the joint spheres (default red). */
  Eigen::Vector3d joint_color = Eigen::Vector3d (0.85, 0.10, 0.10);
  /** \brief Colour of the bone tubes (default yellow). */
  Eigen::Vector3d bone_color = Eigen::Vector3d (0.95, 0.80, 0.15);
};

/** \brief Off-screen VTK rendering of triangle meshes (one colour, per-vertex colours or
  * labels, any opacity) and skeletons (joints of one frame as spheres, bones as tubes) to PNG.
  *
  * The renderer only keeps copies of what is added; the VTK pipeline and its OpenGL context
  * exist during renderToPng() alone, so a SceneRenderer can be built and filled anywhere,
  * with or without a display. Rendering itself needs an OpenGL context: with Debian's VTK
  * 9.1 (X11 only, no EGL or OSMesa) that means an X server, e.g. `xvfb-run`;
  * isRenderingAvailable() says whether there is one, and renderToPng() throws rather than
  * letting VTK abort when there is not.
  *
  * \code
  * pcl::kinematics::visualization::SceneRenderer renderer;
  * renderer.addLabeledMesh (mesh, labels);
  * renderer.addSkeleton (skeleton, 0);
  * renderer.setCamera (Eigen::Vector3d (0, 0, -1), Eigen::Vector3d (0, 1, 0));
  * renderer.renderToPng ("frame.png", 800, 600);
  * \endcode
  */
class SceneRenderer
{
public:
  using Ptr = std::shared_ptr<SceneRenderer>;
  using ConstPtr = std::shared_ptr<const SceneRenderer>;

  /** \brief An empty scene: white background, camera looking along -z with +y up. */
  SceneRenderer ();
  /** \brief Releases the copies of the added geometry. */
  ~SceneRenderer ();
  /** \brief Copies the scene. */
  SceneRenderer (const SceneRenderer& other);
  /** \brief Copies the scene. */
  SceneRenderer&
  operator= (const SceneRenderer& other);
  /** \brief Moves the scene. */
  SceneRenderer (SceneRenderer&& other) noexcept;
  /** \brief Moves the scene. */
  SceneRenderer&
  operator= (SceneRenderer&& other) noexcept;

  /** \brief True when an off-screen OpenGL context can be created on this machine (an X
    * server that answers and OpenGL 3.2 on it).
    * \param[out] reason when not null and the answer is false, receives why
    */
  static bool
  isRenderingAvailable (std::string* reason = nullptr);

  /** \brief The colour of \a label in the label colour map: a fixed palette of well-separated
    * colours for labels 0 to 19 (Kelly-style, pairwise RGB distance > 0.15), golden-ratio hue
    * steps with cycling value and saturation beyond (consecutive labels > 0.3 apart, hues never
    * repeat); every negative label (undefined, -1) is mid grey (0.6, 0.6, 0.6).
    */
  static Eigen::Vector3d
  labelColor (int label);

  /** \brief Adds \a mesh in one \a color (RGB in [0, 1]) with \a opacity in (0, 1].
    * \throws KinematicsException when the mesh has no faces, a colour component is outside
    *         [0, 1] or the opacity outside (0, 1].
    */
  void
  addMesh (const TriangleMesh& mesh, const Eigen::Vector3d& color, double opacity = 1.0);

  /** \brief Adds \a mesh with one colour per vertex (RGB in [0, 1]) and \a opacity in (0, 1].
    * \throws KinematicsException when the mesh has no faces, \a colors does not have one row
    *         per vertex, a component is outside [0, 1] or the opacity outside (0, 1].
    */
  void
  addMesh (const TriangleMesh& mesh, const VertexColors& colors, double opacity = 1.0);

  /** \brief Adds \a mesh coloured by one label per vertex through labelColor().
    * \throws KinematicsException when the mesh has no faces, \a labels does not have one entry
    *         per vertex or the opacity is outside (0, 1].
    */
  void
  addLabeledMesh (const TriangleMesh& mesh, const std::vector<int>& labels, double opacity = 1.0);

  /** \brief Adds joints at \a positions (unknown ones are left out) as spheres and each bone
    * between two known joints as a tube.
    * \throws KinematicsException when a bone names a joint outside \a positions, a position is
    *         not finite, a radius is negative or a colour component is outside [0, 1].
    */
  void
  addSkeleton (const std::vector<Skeleton::Position>& positions,
               const std::vector<SkeletonBone>& bones, const SkeletonStyle& style = {});

  /** \brief Adds frame \a frame of \a skeleton (its positions in that frame and its bones).
    * \throws KinematicsException when \a frame is not a frame of \a skeleton, or as above.
    */
  void
  addSkeleton (const Skeleton& skeleton, int frame, const SkeletonStyle& style = {});

  /** \brief Removes every mesh and skeleton (the camera and background stay). */
  void
  clear ();

  /** \brief Number of meshes added. */
  int
  meshCount () const;

  /** \brief Number of skeletons added. */
  int
  skeletonCount () const;

  /** \brief Sets the direction the camera looks along and the up direction on screen; the
    * camera is framed automatically at render time: it looks at the centre of the bounding box
    * of everything added, from just far enough that every mesh vertex and joint centre is in
    * the picture with a 5% margin. Defaults: view (0, 0, -1), up (0, 1, 0).
    * \throws KinematicsException when a vector is zero or not finite, or both are parallel.
    */
  void
  setCamera (const Eigen::Vector3d& view_direction, const Eigen::Vector3d& view_up);

  /** \brief The direction the camera looks along (unit length). */
  const Eigen::Vector3d&
  getViewDirection () const { return view_direction_; }

  /** \brief The up direction on screen (unit length). */
  const Eigen::Vector3d&
  getViewUp () const { return view_up_; }

  /** \brief Sets the zoom factor applied after automatic framing (default 1; > 1 moves
    * closer).
    * \throws KinematicsException when \a zoom is not positive and finite.
    */
  void
  setZoom (double zoom);

  /** \brief The zoom factor applied after automatic framing. */
  double
  getZoom () const { return zoom_; }

  /** \brief Sets the background colour (RGB in [0, 1]; default white).
    * \throws KinematicsException when a component is outside [0, 1].
    */
  void
  setBackgroundColor (const Eigen::Vector3d& color);

  /** \brief The background colour. */
  const Eigen::Vector3d&
  getBackgroundColor () const { return background_; }

  /** \brief Renders the scene off screen into a \a width x \a height RGB PNG at \a path. The
    * file appears whole or not at all (written under a temporary name in the same folder,
    * then renamed).
    * \throws KinematicsException when the scene is empty, a size is outside [16, 8192], no
    *         OpenGL context can be created (see isRenderingAvailable()), VTK reports an error
    *         or the file cannot be written.
    */
  void
  renderToPng (const std::string& path, int width, int height) const;

private:
  struct Scene;

  std::unique_ptr<Scene> scene_;
  Eigen::Vector3d view_direction_;
  Eigen::Vector3d view_up_;
  double zoom_ = 1.0;
  Eigen::Vector3d background_;
};

}  // namespace visualization
}  // namespace kinematics
}  // namespace pcl
