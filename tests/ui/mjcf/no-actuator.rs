// No actuator says which joints are active.
kinematics::mechanism! {
    pub planar mechanism FiveBar from mjcf("../../../../tests/ui/mjcf/no-actuator.xml") {
        task: x, y;
    }
}

fn main() {}
