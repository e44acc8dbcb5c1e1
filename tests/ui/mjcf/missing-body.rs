// A platform the file does not have.
kinematics::mechanism! {
    pub planar mechanism FiveBar from mjcf("../../../../tests/ui/mjcf/five-bar.xml", platform = "nowhere") {
        task: x, y;
    }
}

fn main() {}
