// A base that the constrained bodies do not hang from.
kinematics::mechanism! {
    pub planar mechanism FiveBar from mjcf("../../../../tests/ui/mjcf/five-bar.xml", base = "right_upper") {
        task: x, y;
    }
}

fn main() {}
