// A chain through a mimic joint.
kinematics::leg! {
    pub spatial leg Arm from urdf("../../../../tests/ui/urdf/arm.urdf", base = "base_link", tip = "finger_left") {
        active shoulder;
    }
}

fn main() {}
