use landing::{reproduce::*, BalanceRule};
fn main() {
    for rule in [BalanceRule::Capture, BalanceRule::Paper] {
        let r = Reproduction::compute(rule);
        println!("== {rule:?}");
        for c in r.claims() {
            println!(
                "{} {} | {} | {}",
                if c.holds { "OK  " } else { "FAIL" },
                c.id,
                c.claim,
                c.computed
            );
        }
    }
}
