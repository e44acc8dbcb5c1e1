// Links no chain of joints joins.
kinematics::leg! {
    pub spatial leg Arm from urdf("../../../../tests/ui/urdf/arm.urdf", base = "island", tip = "tool0") {
        active shoulder;
    }
}

fn main() {}
