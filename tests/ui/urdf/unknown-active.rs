// An active joint that is not on the chain.
kinematics::leg! {
    pub spatial leg Arm from urdf("../../../../tests/ui/urdf/arm.urdf", base = "base_link", tip = "fore") {
        active shoulder, wrist;
    }
}

fn main() {}
