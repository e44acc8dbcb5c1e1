// An origin of two numbers.
kinematics::leg! {
    pub spatial leg Arm from urdf("../../../../tests/ui/urdf/arm.urdf", base = "islet", tip = "reef") {
        active short_origin;
    }
}

fn main() {}
