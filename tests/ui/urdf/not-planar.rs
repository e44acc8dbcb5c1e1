// A planar leg whose chain turns out of the plane.
kinematics::leg! {
    pub planar leg Arm from urdf("../../../../tests/ui/urdf/arm.urdf", base = "base_link", tip = "tool0") {
        active shoulder;
    }
}

fn main() {}
