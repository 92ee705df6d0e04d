#pragma once

#include <pcl/kinematics/synthetic/body_model.h>

#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace synthetic {

/** \brief A stylised human, 1.8 units tall (metres), y up, facing +z, its left at +x:
  * pelvis (root), chest, neck, head; per side shoulder, elbow, wrist and hand, hip, knee, ankle
  * and foot (20 joints, 14 of them bending). Walking-like arm and leg swing; contacts
  * "right hand on right hip" and "left hand on head".
  */
BodyModel
makeHumanBody ();

/** \brief A dog-like quadruped, about 1.05 tall and 1.9 long, facing +z: spine, neck, head, a
  * three-segment tail and four legs of three joints with a trotting rhythm (25 joints); contact
  * "tail on left hind thigh".
  */
BodyModel
makeQuadrupedBody ();

/** \brief An octopus: a mantle and eight arms of three segments each, curling in a wave around
  * the body (34 joints); contact "arm 0 touches arm 1".
  */
BodyModel
makeOctopusBody ();

/** \brief A snake of eight segments lying along z (2 units long), swimming with a lateral
  * travelling wave (9 joints); contact "head bites tail" (a ring).
  */
BodyModel
makeSnakeBody ();

/** \brief Names of the presets: "human", "quadruped", "octopus", "snake". */
std::vector<std::string>
presetNames ();

/** \brief The preset body called \a name. \throws KinematicsException for an unknown name. */
BodyModel
makePresetBody (const std::string& name);

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
