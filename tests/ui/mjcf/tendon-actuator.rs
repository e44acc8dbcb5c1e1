// An actuator that drives a tendon.
kinematics::mechanism! {
    pub planar mechanism FiveBar from mjcf("../../../../tests/ui/mjcf/tendon-actuator.xml") {
        task: x, y;
    }
}

fn main() {}
