// Two legs that share a joint.
kinematics::mechanism! {
    pub planar mechanism FiveBar from mjcf("../../../../tests/ui/mjcf/shared-joint.xml") {
        task: x, y;
    }
}

fn main() {}
