// A chain declared planar whose elbow turns about x.
kinematics::mechanism! {
    pub planar mechanism FiveBar from mjcf("../../../../tests/ui/mjcf/tilted.xml") {
        task: x, y;
    }
}

fn main() {}
