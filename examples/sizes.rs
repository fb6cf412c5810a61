fn main() {
    use std::mem::size_of;
    println!("Vessel {}", size_of::<narrows::ship::Vessel>());
    println!("Helm {}", size_of::<narrows::helm::Helm>());
    println!("Felt {}", size_of::<narrows::world::Felt>());
    println!("PairEffect {}", size_of::<narrows::world::PairEffect>());
    println!(
        "StepCoefficients {}",
        size_of::<narrows::ship::polynomial::StepCoefficients>()
    );
    println!(
        "ValidityTally {}",
        size_of::<narrows::validity::ValidityTally>()
    );
    println!("Sensed {}", size_of::<narrows::ship::vessel::Sensed>());
    println!("Local {}", size_of::<narrows::water::Local>());
}
