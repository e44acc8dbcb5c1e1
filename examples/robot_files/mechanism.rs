// Robots read from their description files in `examples/robots/`: a UR5
// arm from its URDF file, and the Stewart-Gough platform of
// `examples/stewart` from an MJCF file.

kinematics::leg! {
    /// The UR5 of `examples/robots/ur5.urdf`, from the world to its tool.
    pub spatial leg Ur5 from urdf("examples/robots/ur5.urdf", base = "world", tip = "tool0") {
        active shoulder_pan_joint, shoulder_lift_joint, elbow_joint;
        active wrist_1_joint, wrist_2_joint, wrist_3_joint;
    }
}

kinematics::mechanism! {
    /// The Stewart platform of `examples/stewart` as MuJoCo writes it
    /// (`examples/robots/stewart.xml`): struts drawn turned towards the
    /// platform at its home pose (hinge and slide reference values), the
    /// platform on a free joint, and the struts' ends joined to it three
    /// ways: connects between bodies, connects between sites, and ball
    /// joints welded to it (with and without `relpose`).
    pub spatial mechanism StewartFromFile from mjcf("examples/robots/stewart.xml") {
        task: x, y, z, rx, ry, rz;
    }
}
